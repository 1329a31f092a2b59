// delay_stream: the delay-stream controller (paper Sections 4.3, 4.3.1, 5.1), the RTL twin
// of modules/delay_stream.h (docs/rtl.md): the ring buffer's pointers in DRAM, its writing
// end (rtl/delay_stream_writer.sv: the vertex compression) and its reading end
// (rtl/delay_stream_reader.sv: the decompression), each with its vertex history
// (rtl/vertex_history.sv) and its own memory channel.
//
// Function
//   The ring is cfg_capacity_i bytes at cfg_base_i. head_o is the offset of its oldest
//   byte, used_o the bytes it holds; the writer appends at head + used (modulo the
//   capacity) and waits while an entry does not fit (full_o: the ring is full, and the
//   controller may give Stage 2 a volume's entries before its classification is complete,
//   Section 4.3.1); the reader takes the oldest entry. The ring's bytes are the TLM unit's,
//   byte for byte (docs/accounting.md, "Counters").
//
// Interface: the writer's in_*, done_* and mw_* channels, the reader's rd_*, rsp_*, mr_req_*
//   and mr_rsp_* channels (see their modules); cfg_* constant while out of reset, with
//   cfg_entries_i = 2^cfg_index_bits_i the vertex history's slots; head_o, used_o, full_o,
//   writer_state_o, reader_state_o observe the state registers.
//
// Reset: rst_ni low at a rising edge empties the ring and both histories (synchronous).
//
// Latency: the writer's commit and the reader's free change used_o at their rising edge;
// see the writer and the reader for theirs.
//
// Mutations (docs/rtl.md, "Mutations"): built with HSVSIM_MUTANTS, the block and its writer
// and reader have the pin mutation_i, and each mutation of rtl/delay_stream_mutants.svh acts
// while mutation_i names it (0: none): here the head's wrap, the bytes freed and the bytes
// written; in the writer the write channel's valid, its ready and the fit test; in the
// reader the read channels' readies.
//
// Assertions: the head stays in the ring, the ring never holds more than its capacity, the reader never frees bytes
// the ring does not hold, no byte is written that was not taken, and each channel's own (valid held until ready, known kinds).

module delay_stream #(
    parameter int unsigned HISTORY = 256,  // vertex history slots built, at each end
    parameter int unsigned OFFSET_BITS = 33,  // ring offsets: a ring of up to 4 GiB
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

    input  logic         in_valid_i,
    output logic         in_ready_o,
    input  logic [  1:0] in_kind_i,
    input  logic [383:0] in_triangle_i,
    input  logic [  7:0] in_state_i,
    output logic         done_valid_o,
    input  logic         done_ready_i,
    output logic [  5:0] done_bytes_o,

    output logic         mw_valid_o,
    input  logic         mw_ready_i,
    output logic [ 63:0] mw_addr_o,
    output logic [  5:0] mw_bytes_o,
    output logic [127:0] mw_data_o,
    output logic         mw_last_o,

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

    output logic        mr_req_valid_o,
    input  logic        mr_req_ready_i,
    output logic [63:0] mr_req_addr_o,
    output logic [ 5:0] mr_req_bytes_o,

    input  logic         mr_rsp_valid_i,
    output logic         mr_rsp_ready_o,
    input  logic [127:0] mr_rsp_data_i,
    input  logic         mr_rsp_last_i,

    output logic [OFFSET_BITS-1:0] head_o,
    output logic [OFFSET_BITS-1:0] used_o,
    output logic                   full_o,
    output logic [            2:0] writer_state_o,
    output logic [            2:0] reader_state_o
);

  // The ring's oldest byte, the bytes it holds, and of those the bytes written: the writer
  // takes an entry's space before its beats are out, the reader waits for them.
  logic [OFFSET_BITS-1:0] head_q, used_q, filled_q;

  // The first free byte (head + used < 2 x capacity) and the bytes free.
  logic [OFFSET_BITS:0] tail_sum;
  logic [OFFSET_BITS-1:0] tail, space;
  assign tail_sum = (OFFSET_BITS + 1)'(head_q) + (OFFSET_BITS + 1)'(used_q);
  assign tail = tail_sum >= (OFFSET_BITS + 1)'(cfg_capacity_i) ?
      OFFSET_BITS'(tail_sum - (OFFSET_BITS + 1)'(cfg_capacity_i)) : OFFSET_BITS'(tail_sum);
  assign space = cfg_capacity_i - used_q;

  logic commit, written, free;
  logic [5:0] commit_bytes, free_bytes;

  delay_stream_writer #(
      .HISTORY(HISTORY),
      .OFFSET_BITS(OFFSET_BITS)
  ) writer (
      .clk_i,
      .rst_ni,
`ifdef HSVSIM_MUTANTS
      .mutation_i,
`endif
      .cfg_base_i,
      .cfg_capacity_i,
      .cfg_entries_i,
      .cfg_index_bits_i,
      .in_valid_i,
      .in_ready_o,
      .in_kind_i,
      .in_triangle_i,
      .in_state_i,
      .done_valid_o,
      .done_ready_i,
      .done_bytes_o,
      .tail_i(tail),
      .space_i(space),
      .full_o,
      .commit_o(commit),
      .commit_bytes_o(commit_bytes),
      .written_o(written),
      .mw_valid_o,
      .mw_ready_i,
      .mw_addr_o,
      .mw_bytes_o,
      .mw_data_o,
      .mw_last_o,
      .state_o(writer_state_o)
  );

  delay_stream_reader #(
      .HISTORY(HISTORY),
      .OFFSET_BITS(OFFSET_BITS)
  ) reader (
      .clk_i,
      .rst_ni,
`ifdef HSVSIM_MUTANTS
      .mutation_i,
`endif
      .cfg_base_i,
      .cfg_capacity_i,
      .cfg_entries_i,
      .cfg_index_bits_i,
      .rd_valid_i,
      .rd_ready_o,
      .rd_kind_i,
      .rd_bytes_i,
      .rd_fault_drop_i,
      .rd_fault_dup_i,
      .rsp_valid_o,
      .rsp_ready_i,
      .rsp_triangle_o,
      .rsp_state_o,
      .rsp_error_o,
      .head_i(head_q),
      .filled_i(filled_q),
      .free_o(free),
      .free_bytes_o(free_bytes),
      .mr_req_valid_o,
      .mr_req_ready_i,
      .mr_req_addr_o,
      .mr_req_bytes_o,
      .mr_rsp_valid_i,
      .mr_rsp_ready_o,
      .mr_rsp_data_i,
      .mr_rsp_last_i,
      .state_o(reader_state_o)
  );

`ifdef HSVSIM_MUTANTS
`include "delay_stream_mutants.svh"
`endif

  // The bytes a read gives back, and the bytes the writer's last beat completes.
  logic [OFFSET_BITS-1:0] freed, filling;
`ifdef HSVSIM_MUTANTS
  assign freed = free ? OFFSET_BITS'(free_bytes) + (mutation_i == MutFreesABeatTooMany ? 16 : 0) : '0;
  assign filling = written ? OFFSET_BITS'(commit_bytes) << (mutation_i == MutCountsWritesTwice) : '0;
`else
  assign freed = free ? OFFSET_BITS'(free_bytes) : '0;
  assign filling = written ? OFFSET_BITS'(commit_bytes) : '0;
`endif

  // The head after a free, wrapped at the ring's end.
  logic [OFFSET_BITS:0] head_sum;
  logic [OFFSET_BITS-1:0] next_head;
  logic head_wraps;
  assign head_sum = (OFFSET_BITS + 1)'(head_q) + (OFFSET_BITS + 1)'(freed);
`ifdef HSVSIM_MUTANTS
  assign head_wraps = mutation_i == MutOffByOneHead ? head_sum > (OFFSET_BITS + 1)'(cfg_capacity_i) :
      head_sum >= (OFFSET_BITS + 1)'(cfg_capacity_i);
`else
  assign head_wraps = head_sum >= (OFFSET_BITS + 1)'(cfg_capacity_i);
`endif
  assign next_head = head_wraps ?
      OFFSET_BITS'(head_sum - (OFFSET_BITS + 1)'(cfg_capacity_i)) : OFFSET_BITS'(head_sum);

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      head_q <= '0;
      used_q <= '0;
      filled_q <= '0;
    end else begin
      if (free) head_q <= next_head;
      used_q <= used_q + (commit ? OFFSET_BITS'(commit_bytes) : '0) - freed;
      filled_q <= filled_q + filling - freed;
    end
  end

  assign head_o = head_q;
  assign used_o = used_q;

`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      never_overrun :
      assert (!commit || OFFSET_BITS'(commit_bytes) <= space)
      else $error("delay_stream: an entry of %0d bytes overruns the ring (%0d free)",
                  commit_bytes, space);
      free_within_used :
      assert (freed <= used_q)
      else $error("delay_stream: %0d bytes read back, the ring holds %0d", freed, used_q);
      filled_within_used :
      assert (filled_q <= used_q)
      else $error("delay_stream: %0d bytes written, the ring holds %0d", filled_q, used_q);
      head_in_ring :
      assert (head_q < cfg_capacity_i)
      else $error("delay_stream: the head at offset %0d, past the ring's %0d bytes", head_q,
                  cfg_capacity_i);
      used_within_capacity :
      assert (used_q <= cfg_capacity_i)
      else $error("delay_stream: the ring holds %0d bytes, more than its %0d", used_q,
                  cfg_capacity_i);
    end
  end
  /* verilator coverage_on */
`endif

endmodule
