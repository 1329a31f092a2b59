// delay_stream_writer: the writing end of the delay stream (paper Sections 4.3, 5.1): it
// compresses Stage 1's entries and writes them into the ring; part of rtl/delay_stream.sv,
// the RTL twin of the writer process of modules/delay_stream.h (docs/rtl.md).
//
// Function
//   A triangle (in_kind_i = 0) is looked up vertex by vertex in the writer's history
//   (rtl/vertex_history.sv), one vertex a cycle; a vertex that misses is pushed before the
//   next is looked up, as golden::DelayStreamEncoder::encodeTriangle does. Its entry is the
//   header (per vertex a hit bit above its slot, in the bytes cfg_index_bits_i implies)
//   followed by the 16 bytes of each vertex that missed. A render state (in_kind_i = 1)
//   is a 4-byte word when it differs from the last one written, else nothing. A frame
//   begin (in_kind_i = 2) empties the history and forgets the last render state. An entry
//   waits while the ring has less space than it needs (full_o high: the ring is full), then
//   takes its space (commit_o) and is written in at most two pieces, split at the ring's
//   end, 16 bytes a beat.
//
// Interface (valid/ready; valid, once high, stays high with its data until the transfer)
//   in_*        an entry from Stage 1: in_triangle_i holds byte i of the three vertices'
//               x, y, z, w (float32) at bits 8i+7..8i; in_state_i the stencil method.
//   done_*      the entry is taken (posted): done_bytes_o bytes go into the ring, reported
//               in the cycle their space is taken (the beats follow); 0 when nothing does
//               (a repeated render state, a frame begin).
//   tail_i, space_i  the ring's first free byte and the bytes free (rtl/delay_stream.sv)
//   commit_o    the entry's commit_bytes_o bytes are taken, at this rising edge (with the
//               done transfer)
//   written_o   the entry's last beat is taken at this rising edge: its commit_bytes_o bytes
//               may be read
//   mw_*        the memory write channel: one beat carries bytes 16j..16j+15 of a piece of
//               mw_bytes_o bytes written at mw_addr_o; the piece's last beat has mw_last_o.
//               Bytes of a beat past the piece's end are don't-care.
//
// Latency: a triangle takes 1 cycle to accept, 3 to look up and 1 to take its space and
// report done, then one a beat (ceil(piece / 16) per piece) before the next entry is
// accepted; a render state skips the look-up, a frame begin or a repeated state is done
// the cycle after it is accepted.

module delay_stream_writer #(
    parameter int unsigned HISTORY = 256,  // vertex history slots built
    parameter int unsigned OFFSET_BITS = 33,
    localparam int unsigned SlotBits = $clog2(HISTORY),
    localparam int unsigned CountBits = $clog2(HISTORY + 1)
) (
    input logic                   clk_i,
    input logic                   rst_ni,
`ifdef HSVSIM_MUTANTS
    input logic [            7:0] mutation_i,
`endif
    /* verilator coverage_off */  // configuration: constant out of reset, no toggles to cover
    input logic [           63:0] cfg_base_i,
    input logic [OFFSET_BITS-1:0] cfg_capacity_i,
    input logic [  CountBits-1:0] cfg_entries_i,
    input logic [            3:0] cfg_index_bits_i,  // log2(cfg_entries_i)
    /* verilator coverage_on */

    input  logic         in_valid_i,
    output logic         in_ready_o,
    input  logic [  1:0] in_kind_i,
    input  logic [383:0] in_triangle_i,
    input  logic [  7:0] in_state_i,

    output logic       done_valid_o,
    input  logic       done_ready_i,
    output logic [5:0] done_bytes_o,

    input  logic [OFFSET_BITS-1:0] tail_i,
    input  logic [OFFSET_BITS-1:0] space_i,
    output logic                   full_o,
    output logic                   commit_o,
    output logic [            5:0] commit_bytes_o,
    output logic                   written_o,

    output logic         mw_valid_o,
    input  logic         mw_ready_i,
    output logic [ 63:0] mw_addr_o,
    output logic [  5:0] mw_bytes_o,
    output logic [127:0] mw_data_o,
    output logic         mw_last_o,

    output logic [2:0] state_o
);

  typedef enum logic [2:0] {
    Idle,
    Lookup,
    Space,
    Write,
    Done
  } state_e;

  localparam logic [1:0] KindTriangle = 2'd0;
  localparam logic [1:0] KindState = 2'd1;

  state_e state_q;
  logic [383:0] triangle_q;
  logic [383:0] missed_q;  // the vertices that missed, packed in order
  logic [31:0] header_q;
  logic [1:0] vertex_q, misses_q;
  logic [5:0] bytes_q;  // the entry's bytes
  logic has_state_q;
  logic [7:0] state_word_q;
  logic [OFFSET_BITS-1:0] offset_q;  // where the current piece starts in the ring
  logic piece_q;  // 0: up to the ring's end, 1: its rest from the ring's start
  logic [1:0] beat_q;

  // The header's bytes and the entry as the ring holds it.
  logic [2:0] header_bytes;
  logic [4:0] field_bits;
  assign field_bits = 5'(cfg_index_bits_i) + 5'd1;
  assign header_bytes = 3'((6'd3 * 6'(field_bits) + 6'd7) >> 3);
  logic [511:0] entry;
  assign entry = (512'(missed_q) << (8 * header_bytes)) | 512'(header_q);

  // The look-up of the current vertex.
  logic [127:0] vertex;
  logic hit;
  logic [SlotBits-1:0] slot;
  logic push, clear;
  logic [127:0] unused_read_vertex;  // the writer only searches its history
  logic unused_read_filled;
  assign vertex = triangle_q[128*vertex_q+:128];
  assign push = state_q == Lookup && !hit;
  assign clear = state_q == Idle && in_valid_i && in_kind_i == 2'd2;

  vertex_history #(
      .ENTRIES(HISTORY)
  ) history (
      .clk_i,
      .rst_ni,
      .cfg_entries_i,
      .clear_i(clear),
      .push_i(push),
      .push_vertex_i(vertex),
      .find_i(state_q == Lookup),
      .find_vertex_i(vertex),
      .find_hit_o(hit),
      .find_slot_o(slot),
      .read_slot_i('0),
      .read_vertex_o(unused_read_vertex),
      .read_filled_o(unused_read_filled)
  );

  // The two pieces of the entry: up to the ring's end, and the rest.
  logic [OFFSET_BITS-1:0] to_end;
  logic [5:0] first_piece, piece_bytes, piece_from;
  assign to_end = cfg_capacity_i - offset_q;
  assign first_piece = piece_q ? 6'd0 : (to_end < OFFSET_BITS'(bytes_q) ? 6'(to_end) : bytes_q);
  logic [5:0] first_bytes_q;
  assign piece_bytes = piece_q ? bytes_q - first_bytes_q : first_piece;
  assign piece_from = piece_q ? first_bytes_q : 6'd0;

  // Whether the memory takes the current beat.
  logic beat_taken;
`ifdef HSVSIM_MUTANTS
`include "delay_stream_mutants.svh"
  assign beat_taken = mw_ready_i || mutation_i == MutIgnoresReady;
  assign full_o = state_q == Space && OFFSET_BITS'(bytes_q) >
      space_i + (mutation_i == MutOverrunsByABeat ? 16 : 0);
  logic stuck_q;  // MutStuckWriteValid: valid stays up a cycle after an entry's last beat
  always_ff @(posedge clk_i) begin
    stuck_q <= rst_ni && mutation_i == MutStuckWriteValid && state_q == Write && mw_ready_i &&
        written_o;
  end
  assign mw_valid_o = state_q == Write || stuck_q;
`else
  assign beat_taken = mw_ready_i;
  assign full_o = state_q == Space && OFFSET_BITS'(bytes_q) > space_i;
  assign mw_valid_o = state_q == Write;
`endif
  assign in_ready_o = state_q == Idle;
  assign commit_o = state_q == Space && !full_o && done_ready_i;
  assign commit_bytes_o = bytes_q;
  assign mw_addr_o = cfg_base_i + 64'(offset_q);
  assign mw_bytes_o = piece_bytes;
  assign mw_data_o = 128'(entry >> (8 * (32'(piece_from) + 16 * 32'(beat_q))));
  assign mw_last_o = 32'(beat_q) * 16 + 16 >= 32'(piece_bytes);
  assign written_o = mw_valid_o && beat_taken && mw_last_o && (piece_q || first_piece == bytes_q);
  assign done_valid_o = state_q == Done || (state_q == Space && !full_o);
  assign done_bytes_o = bytes_q;
  assign state_o = state_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      state_q <= Idle;
      has_state_q <= 1'b0;
      state_word_q <= '0;
      bytes_q <= '0;
    end else begin
      unique case (state_q)
        Idle:
        if (in_valid_i) begin
          triangle_q <= in_triangle_i;
          missed_q <= '0;
          header_q <= '0;
          vertex_q <= '0;
          misses_q <= '0;
          bytes_q <= '0;
          if (in_kind_i == KindTriangle) begin
            bytes_q <= 6'(header_bytes);
            state_q <= Lookup;
          end else if (in_kind_i == KindState) begin
            if (!has_state_q || state_word_q != in_state_i) begin
              header_q <= {24'd0, in_state_i};
              bytes_q <= 6'd4;
              state_q <= Space;
            end else begin
              state_q <= Done;
            end
            has_state_q <= 1'b1;
            state_word_q <= in_state_i;
          end else begin
            has_state_q <= 1'b0;
            state_q <= Done;
          end
        end
        Lookup: begin
          if (hit) begin
            header_q <= header_q |
                ((32'(1) << cfg_index_bits_i | 32'(slot)) << (32'(field_bits) * 32'(vertex_q)));
          end else begin
            missed_q[128*misses_q+:128] <= vertex;
            misses_q <= misses_q + 1'b1;
            bytes_q <= bytes_q + 6'd16;
          end
          vertex_q <= vertex_q + 1'b1;
          if (vertex_q == 2'd2) state_q <= Space;
        end
        Space:
        if (commit_o) begin
          offset_q <= tail_i;
          piece_q <= 1'b0;
          beat_q <= '0;
          state_q <= Write;
        end
        Write:
        if (beat_taken) begin
          beat_q <= beat_q + 1'b1;
          if (mw_last_o) begin
            beat_q <= '0;
            if (!piece_q && first_piece != bytes_q) begin
              first_bytes_q <= first_piece;
              piece_q <= 1'b1;
              offset_q <= '0;
            end else begin
              state_q <= Idle;
            end
          end
        end
        Done: if (done_ready_i) state_q <= Idle;
        default: state_q <= Idle;
      endcase
    end
  end

`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  mw_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      mw_valid_o && !mw_ready_i |=> mw_valid_o && $stable(mw_addr_o) && $stable(mw_data_o))
  else $error("delay_stream: a memory write beat changed before it was taken");
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      in_kind_known :
      assert (!in_valid_i || in_kind_i != 2'd3)
      else $error("delay_stream: an entry of unknown kind %0d", in_kind_i);
      in_valid_held :
      assert (!$past(in_valid_i && !in_ready_o) || in_valid_i)
      else $error("delay_stream: an entry withdrawn before it was taken");
    end
  end
  /* verilator coverage_on */
`endif

endmodule
