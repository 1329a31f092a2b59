// psv_hold_table: one stage's half of the PSV pool's line interlock (rtl/psv_pool.sv): the
// ranges of PSV lines the stage holds, checked against the other stage's.
//
// Function
//   A hold of lines first..last is taken when no line of it is in one of the other
//   stage's entries, an entry is vacant and the parent does not block it (the other stage
//   wins a tie); it goes into the lowest vacant entry. A drop frees the entry whose range
//   starts at drop_first; a hold may take the entry a drop frees in the same cycle.
//
// Interface
//   hold_*   valid/ready (a transfer at a rising edge with both high; valid, once high,
//            stays high with its range until the transfer). hold_block_i: the parent's
//            veto.
//   drop_*   always accepted.
//   other_*  the other stage's entries (flattened: entry e at bits e*LINE_BITS).
//   entry_*  this stage's entries, for the other stage and the parent's checks.
//
// Latency: a transfer takes effect at its rising edge. Reset: synchronous, rst_ni low.
//
// Assertions: a drop of a range not held, a line held twice, a hold into a full table, a
// range with last before first, a hold request changed before its ready.

module psv_hold_table #(
    parameter int unsigned STAGE = 1,  // 1 or 2, for the assertions' messages
    parameter int unsigned ENTRIES = 8,
    parameter int unsigned LINE_BITS = 32,
    localparam int unsigned SlotBits = $clog2(ENTRIES),
    localparam int unsigned CountBits = $clog2(ENTRIES + 1)
) (
    input logic clk_i,
    input logic rst_ni,

    input  logic                 hold_valid_i,
    output logic                 hold_ready_o,
    input  logic [LINE_BITS-1:0] hold_first_i,
    input  logic [LINE_BITS-1:0] hold_last_i,
    input  logic                 hold_block_i,
    input  logic                 drop_valid_i,
    input  logic [LINE_BITS-1:0] drop_first_i,

    input logic [        ENTRIES-1:0] other_valid_i,
    input logic [ENTRIES*LINE_BITS-1:0] other_first_i,
    input logic [ENTRIES*LINE_BITS-1:0] other_last_i,

    output logic [          ENTRIES-1:0] entry_valid_o,
    output logic [ENTRIES*LINE_BITS-1:0] entry_first_o,
    output logic [ENTRIES*LINE_BITS-1:0] entry_last_o,
    output logic [        CountBits-1:0] held_o
);

  logic [ENTRIES-1:0] valid_q;
  logic [ENTRIES*LINE_BITS-1:0] first_q, last_q;

  // Per entry: freed by this cycle's drop, vacant for this cycle's hold.
  logic [ENTRIES-1:0] drop_match, vacant;
  logic other_holds, own_holds, drop_found, table_full;
  logic [SlotBits-1:0] free_slot;

  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    other_holds = 1'b0;
    own_holds = 1'b0;
    for (int unsigned e = 0; e < ENTRIES; e++) begin
      /* verilator coverage_on */
      drop_match[e] = drop_valid_i && valid_q[e] && first_q[e*LINE_BITS+:LINE_BITS] == drop_first_i;
      vacant[e] = !valid_q[e] || drop_match[e];
      if (other_valid_i[e] && other_first_i[e*LINE_BITS+:LINE_BITS] <= hold_last_i &&
          hold_first_i <= other_last_i[e*LINE_BITS+:LINE_BITS]) begin
        other_holds = 1'b1;
      end
      if (!vacant[e] && first_q[e*LINE_BITS+:LINE_BITS] <= hold_last_i &&
          hold_first_i <= last_q[e*LINE_BITS+:LINE_BITS]) begin
        own_holds = 1'b1;
      end
    end
    drop_found = |drop_match;
    table_full = !(|vacant);
    free_slot = '0;
    /* verilator coverage_off */
    for (int e = ENTRIES - 1; e >= 0; e--) begin
      /* verilator coverage_on */
      if (vacant[e]) free_slot = SlotBits'(e);
    end
  end
  assign hold_ready_o = !other_holds && !table_full && !hold_block_i;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      valid_q <= '0;
      first_q <= '0;
      last_q <= '0;
    end else begin
      // A hold may take the entry dropped in this cycle: its assignment comes last.
      valid_q <= valid_q & ~drop_match;
      if (hold_valid_i && hold_ready_o) begin
        valid_q[free_slot] <= 1'b1;
        first_q[free_slot*LINE_BITS+:LINE_BITS] <= hold_first_i;
        last_q[free_slot*LINE_BITS+:LINE_BITS] <= hold_last_i;
      end
    end
  end

  assign entry_valid_o = valid_q;
  assign entry_first_o = first_q;
  assign entry_last_o = last_q;
  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    held_o = '0;
    for (int unsigned e = 0; e < ENTRIES; e++) held_o = held_o + CountBits'(valid_q[e]);
  end
  /* verilator coverage_on */

  // Assertions (docs/rtl.md): each stops the run with this block, the time and its label.
`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      drop_of_unheld :
      assert (!drop_valid_i || drop_found)
      else $error("psv_pool: stage %0d drops lines from %0h, which it does not hold", STAGE,
                  drop_first_i);
      hold_of_held :
      assert (!hold_valid_i || !hold_ready_o || !own_holds)
      else $error("psv_pool: stage %0d holds a line of %0h..%0h twice", STAGE, hold_first_i,
                  hold_last_i);
      hold_into_full_table :
      assert (!hold_valid_i || !table_full || other_holds)
      else $error("psv_pool: stage %0d holds more than %0d lines", STAGE, ENTRIES);
      hold_backwards :
      assert (!hold_valid_i || hold_first_i <= hold_last_i)
      else $error("psv_pool: stage %0d holds lines %0h..%0h, last before first", STAGE,
                  hold_first_i, hold_last_i);
    end
  end
  hold_request_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      hold_valid_i && !hold_ready_o |=> hold_valid_i && $stable(hold_first_i) &&
      $stable(hold_last_i))
  else $error("psv_pool: stage %0d's hold request changed before it was served", STAGE);
  /* verilator coverage_on */
`endif

endmodule
