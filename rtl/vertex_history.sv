// vertex_history: the vertex history of the delay stream's compression (paper Section 5.1);
// the RTL twin of golden::VertexHistory (golden/delay_stream_encoder.h). Each end of the
// stream keeps one: the writer finds a vertex in it, the reader reads a slot out of it.
//
// Function
//   A FIFO of the last cfg_entries_i vertices (128 bits: x, y, z, w as float32) that missed
//   it: a push writes the next slot round-robin; clear empties it. find_* is a CAM search
//   over the filled slots (the lowest slot that matches) while find_i is high; its
//   comparators idle otherwise (operand isolation), and find_hit_o is 0. read_* reads one
//   slot.
//
// Interface
//   cfg_entries_i            slots in use, a power of two in 2..ENTRIES; constant while in use
//   clear_i, push_i          at a rising edge; clear wins over a push in the same cycle
//   find_i, find_vertex_i    -> find_hit_o, find_slot_o (combinational)
//   read_slot_i              -> read_vertex_o, read_filled_o (the slot holds a vertex)
//
// Latency: a push or clear takes effect at its rising edge; the next cycle's find and read
// see it. Find and read are combinational.
//
// Assertions: cfg_entries_i is a power of two within the slots built.

module vertex_history #(
    parameter int unsigned ENTRIES = 256,  // slots built
    localparam int unsigned SlotBits = $clog2(ENTRIES),
    localparam int unsigned CountBits = $clog2(ENTRIES + 1)
) (
    input logic                 clk_i,
    input logic                 rst_ni,
    /* verilator coverage_off */  // configuration: constant out of reset, no toggles to cover
    input logic [CountBits-1:0] cfg_entries_i,
    /* verilator coverage_on */

    input logic         clear_i,
    input logic         push_i,
    input logic [127:0] push_vertex_i,

    input  logic           find_i,
    input  logic [  127:0] find_vertex_i,
    output logic           find_hit_o,
    output logic [SlotBits-1:0] find_slot_o,

    input  logic [SlotBits-1:0] read_slot_i,
    output logic [       127:0] read_vertex_o,
    output logic                read_filled_o
);

  logic [127:0] slots_q[ENTRIES];
  logic [CountBits-1:0] count_q;
  logic [SlotBits-1:0] next_q;

  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    find_hit_o  = 1'b0;
    find_slot_o = '0;
    /* verilator coverage_on */
    if (find_i) begin
      for (int s = ENTRIES - 1; s >= 0; s--) begin
        if (CountBits'(s) < count_q && slots_q[s] == find_vertex_i) begin
          find_hit_o  = 1'b1;
          find_slot_o = SlotBits'(s);
        end
      end
    end
  end

  assign read_vertex_o = slots_q[read_slot_i];
  assign read_filled_o = CountBits'(read_slot_i) < count_q;

  logic [CountBits-1:0] next_plus_one;
  assign next_plus_one = CountBits'(next_q) + 1'b1;

  always_ff @(posedge clk_i) begin
    if (!rst_ni || clear_i) begin
      count_q <= '0;
      next_q  <= '0;
    end else if (push_i) begin
      slots_q[next_q] <= push_vertex_i;
      next_q <= next_plus_one == cfg_entries_i ? '0 : SlotBits'(next_plus_one);
      if (count_q != cfg_entries_i) count_q <= count_q + 1'b1;
    end
  end

`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      entries_in_range :
      assert (cfg_entries_i >= 2 && 32'(cfg_entries_i) <= ENTRIES &&
              (cfg_entries_i & (cfg_entries_i - 1'b1)) == '0)
      else $error("vertex_history: %0d entries, not a power of two in 2..%0d", cfg_entries_i,
                  ENTRIES);
    end
  end
  /* verilator coverage_on */
`endif

endmodule
