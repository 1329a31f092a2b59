// delay_stream_reader: the reading end of the delay stream (paper Sections 4.3, 5.1): it
// reads an entry back from the ring and decompresses it for Stage 2; part of
// rtl/delay_stream.sv, the RTL twin of the reader process of modules/delay_stream.h
// (docs/rtl.md).
//
// Function
//   A request names the kind of the ring's oldest entry and its bytes (the controller keeps
//   both beside the ring, as the TLM unit does). The reader reads the entry in at most two
//   pieces, split at the ring's end, frees its space (free_o) when its data is in, and
//   decodes it: per vertex, one a cycle, a hit bit reads its slot of the reader's history
//   (rtl/vertex_history.sv), a miss takes the entry's next 16 bytes and is pushed, as
//   golden::DelayStreamDecoder does. A frame begin (rd_kind_i = 2) empties the history and
//   has no response.
//
// Interface (valid/ready; valid, once high, stays high with its data until the transfer)
//   rd_*        a request: rd_kind_i 0 triangle, 1 render state, 2 frame begin; rd_bytes_i
//               the entry's bytes. rd_fault_drop_i and rd_fault_dup_i arm the delay
//               stream's faults on a triangle (modules/delay_stream.h): its response is
//               never given, or given twice.
//   rsp_*       the entry: rsp_triangle_o in in_triangle_i's byte order
//               (rtl/delay_stream_writer.sv), rsp_state_o the state word; rsp_error_o when
//               the bytes are not an entry of their kind (short, long, or a hit on an empty
//               slot).
//   head_i      the ring's oldest byte (rtl/delay_stream.sv)
//   filled_i    the bytes from the head the writer has written: a request waits (rd_ready_o
//               low) until its entry's bytes are all written
//   free_o      free_bytes_o bytes at the head are read, at this rising edge
//   mr_req_*    the memory read channel's requests: mr_req_bytes_o bytes at mr_req_addr_o
//   mr_rsp_*    its data, 16 bytes a beat (bytes 16j..16j+15 of the piece), the last beat
//               with mr_rsp_last_i
//
// Latency: a request takes 1 cycle to accept, then per piece 1 to request and one a beat
// from the memory's first beat, then 3 cycles to decode a triangle, then the response.

module delay_stream_reader #(
    parameter int unsigned HISTORY = 256,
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
    input logic [            3:0] cfg_index_bits_i,
    /* verilator coverage_on */

    input  logic       rd_valid_i,
    output logic       rd_ready_o,
    input  logic [1:0] rd_kind_i,
    input  logic [5:0] rd_bytes_i,
    input  logic       rd_fault_drop_i,
    input  logic       rd_fault_dup_i,

    output logic         rsp_valid_o,
    input  logic         rsp_ready_i,
    output logic [383:0] rsp_triangle_o,
    output logic [ 31:0] rsp_state_o,
    output logic         rsp_error_o,

    input  logic [OFFSET_BITS-1:0] head_i,
    input  logic [OFFSET_BITS-1:0] filled_i,
    output logic                   free_o,
    output logic [            5:0] free_bytes_o,

    output logic        mr_req_valid_o,
    input  logic        mr_req_ready_i,
    output logic [63:0] mr_req_addr_o,
    output logic [ 5:0] mr_req_bytes_o,

    input  logic         mr_rsp_valid_i,
    output logic         mr_rsp_ready_o,
    input  logic [127:0] mr_rsp_data_i,
    input  logic         mr_rsp_last_i,

    output logic [2:0] state_o
);

  typedef enum logic [2:0] {
    Idle,
    Request,
    Data,
    Decode,
    Respond,
    Repeat
  } state_e;

  localparam logic [1:0] KindTriangle = 2'd0;
  localparam logic [1:0] KindState = 2'd1;
  localparam logic [1:0] KindFrame = 2'd2;

  state_e state_q;
  logic [1:0] kind_q;
  logic [5:0] bytes_q, first_bytes_q;
  logic drop_q, dup_q, error_q;
  logic [OFFSET_BITS-1:0] offset_q;
  logic piece_q;
  logic [1:0] beat_q, vertex_q, misses_q;
  logic [511:0] entry_q;
  logic [383:0] triangle_q;

  logic [2:0] header_bytes;
  logic [4:0] field_bits;
  assign field_bits = 5'(cfg_index_bits_i) + 5'd1;
  assign header_bytes = 3'((6'd3 * 6'(field_bits) + 6'd7) >> 3);

  // The current vertex's header field and where its bytes would be.
  logic [31:0] field;
  logic field_hit;
  logic [SlotBits-1:0] field_slot;
  assign field = entry_q[31:0] >> (32'(field_bits) * 32'(vertex_q));
  assign field_hit = field[5'(cfg_index_bits_i)];
  assign field_slot = SlotBits'(field & ((32'(1) << cfg_index_bits_i) - 1));
  logic [5:0] vertex_at;
  assign vertex_at = 6'(header_bytes) + 6'(misses_q) * 6'd16;
  logic [127:0] carried;
  assign carried = 128'(entry_q >> (8 * 32'(vertex_at)));

  logic [127:0] history_vertex;
  logic history_filled;
  logic push, clear;
  logic unused_find_hit;  // the reader only reads its history
  logic [SlotBits-1:0] unused_find_slot;
  assign push = state_q == Decode && !field_hit;
  assign clear = state_q == Idle && rd_valid_i && rd_kind_i == KindFrame;

  vertex_history #(
      .ENTRIES(HISTORY)
  ) history (
      .clk_i,
      .rst_ni,
      .cfg_entries_i,
      .clear_i(clear),
      .push_i(push),
      .push_vertex_i(carried),
      .find_i(1'b0),
      .find_vertex_i('0),
      .find_hit_o(unused_find_hit),
      .find_slot_o(unused_find_slot),
      .read_slot_i(field_slot),
      .read_vertex_o(history_vertex),
      .read_filled_o(history_filled)
  );

  logic [OFFSET_BITS-1:0] to_end;
  logic [5:0] first_piece, piece_bytes, piece_from;
  assign to_end = cfg_capacity_i - offset_q;
  assign first_piece = to_end < OFFSET_BITS'(bytes_q) ? 6'(to_end) : bytes_q;
  assign piece_bytes = piece_q ? bytes_q - first_bytes_q : first_piece;
  assign piece_from = piece_q ? first_bytes_q : 6'd0;

  logic data_in;  // the entry's last beat arrives
  assign data_in = state_q == Data && mr_rsp_valid_i && mr_rsp_last_i &&
      (piece_q || first_piece == bytes_q);

  // Whether the memory takes the request, and Stage 2 the response.
  logic request_taken, response_taken;
`ifdef HSVSIM_MUTANTS
`include "delay_stream_mutants.svh"
  assign request_taken = mr_req_ready_i || mutation_i == MutIgnoresReady;
  assign response_taken = rsp_ready_i || mutation_i == MutIgnoresReady;
`else
  assign request_taken = mr_req_ready_i;
  assign response_taken = rsp_ready_i;
`endif

  assign rd_ready_o = state_q == Idle && (rd_kind_i == KindFrame ||
      OFFSET_BITS'(rd_bytes_i) <= filled_i);
  assign mr_req_valid_o = state_q == Request;
  assign mr_req_addr_o = cfg_base_i + 64'(offset_q);
  assign mr_req_bytes_o = piece_bytes;
  assign mr_rsp_ready_o = state_q == Data;
  assign free_o = data_in;
  assign free_bytes_o = bytes_q;
  assign rsp_valid_o = state_q == Respond || state_q == Repeat;
  assign rsp_triangle_o = triangle_q;
  assign rsp_state_o = entry_q[31:0];
  assign rsp_error_o = error_q;
  assign state_o = state_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      state_q <= Idle;
    end else begin
      unique case (state_q)
        Idle:
        if (rd_valid_i && rd_ready_o && rd_kind_i != KindFrame) begin
          kind_q <= rd_kind_i;
          bytes_q <= rd_bytes_i;
          drop_q <= rd_kind_i == KindTriangle && rd_fault_drop_i;
          dup_q <= rd_kind_i == KindTriangle && rd_fault_dup_i;
          error_q <= 1'b0;
          entry_q <= '0;
          offset_q <= head_i;
          piece_q <= 1'b0;
          beat_q <= '0;
          vertex_q <= '0;
          misses_q <= '0;
          state_q <= Request;
        end
        Request: if (request_taken) state_q <= Data;
        Data:
        if (mr_rsp_valid_i) begin
          entry_q <= entry_q | (512'(mr_rsp_data_i) << (8 * (32'(piece_from) + 16 * 32'(beat_q))));
          beat_q <= beat_q + 1'b1;
          if (mr_rsp_last_i) begin
            beat_q <= '0;
            if (!data_in) begin
              first_bytes_q <= first_piece;
              piece_q <= 1'b1;
              offset_q <= '0;
              state_q <= Request;
            end else if (kind_q == KindState) begin
              error_q <= bytes_q != 6'd4;
              state_q <= Respond;
            end else begin
              state_q <= Decode;
            end
          end
        end
        Decode: begin
          if (field_hit) begin
            triangle_q[128*vertex_q+:128] <= history_vertex;
            if (!history_filled) error_q <= 1'b1;
          end else begin
            triangle_q[128*vertex_q+:128] <= carried;
            misses_q <= misses_q + 1'b1;
            if (vertex_at + 6'd16 > bytes_q) error_q <= 1'b1;
          end
          vertex_q <= vertex_q + 1'b1;
          if (vertex_q == 2'd2) begin
            if (vertex_at + (field_hit ? 6'd0 : 6'd16) != bytes_q) error_q <= 1'b1;
            state_q <= drop_q ? Idle : Respond;
          end
        end
        Respond:
        if (response_taken) begin
          state_q <= dup_q ? Repeat : Idle;
        end
        Repeat: if (response_taken) state_q <= Idle;
        default: state_q <= Idle;
      endcase
    end
  end

`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  mr_req_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      mr_req_valid_o && !mr_req_ready_i |=> mr_req_valid_o && $stable(mr_req_addr_o) &&
      $stable(mr_req_bytes_o))
  else $error("delay_stream: a memory read request changed before it was taken");
  rsp_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      rsp_valid_o && !rsp_ready_i |=> rsp_valid_o && $stable(rsp_triangle_o) &&
      $stable(rsp_state_o))
  else $error("delay_stream: an entry changed before Stage 2 took it");
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      rd_kind_known :
      assert (!rd_valid_i || rd_kind_i != 2'd3)
      else $error("delay_stream: a read of unknown kind %0d", rd_kind_i);
      rd_entry_sized :
      assert (!rd_valid_i || !rd_ready_o || rd_kind_i == KindFrame || rd_bytes_i != '0)
      else $error("delay_stream: a read of an entry of no bytes");
      no_data_unasked :
      assert (!mr_rsp_valid_i || state_q == Data)
      else $error("delay_stream: read data came with no read in flight");
    end
  end
  /* verilator coverage_on */
`endif

endmodule
