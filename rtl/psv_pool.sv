// psv_pool: the pool of PSV buffers (paper, Section 5) and the line interlock of the two
// stages' PSV line registers; the RTL twin of modules/psv_pool.h (docs/rtl.md).
//
// Function
//   Stage 1 locks a free buffer at a volume's BSV; Stage 2 releases it after the volume's
//   ESV. A lock takes the lowest-numbered free buffer among the first cfg_buffers_i, a
//   buffer released in the same cycle included, and waits while none is free. A stage holds
//   a range of PSV lines (line indices first..last: one line from its load to its
//   write-back, or a clear block's lines while it is written); a hold waits while the other
//   stage holds any line of the range or the stage's hold table is full. When both stages
//   ask for a common line in one cycle, Stage 2 (the older volume) has it first.
//
// Interface (valid/ready: a transfer happens at a rising edge with valid and ready high;
// valid, once high, stays high with its data until the transfer)
//   lock_*      Stage 1 asks for a buffer; lock_buffer_o is the buffer, valid with ready.
//               lock_fault_i marks the transfer for the psv-pool-releases-early fault:
//               the buffer stays free, and its own release later is ignored.
//   release_*   Stage 2 gives a buffer back; always ready.
//   s1_hold_*, s2_hold_*  a stage asks to hold lines first..last; ready when it may.
//   s1_drop_*, s2_drop_*  a stage lets the range that starts at drop_first go; always
//                         accepted. A drop and a hold of one stage in one cycle: the hold
//                         may take the dropped range's entry and its lines.
//   Each stage's ranges are in a hold table of its own (rtl/psv_hold_table.sv).
//   locked_o, locked_count_o, s1_held_o, s2_held_o  observation of the state registers.
//
// Reset: rst_ni low at a rising edge clears every lock and hold (synchronous).
//
// Latency
//   Every transfer takes effect at its rising edge: zero cycles from the transfer, one
//   cycle from a request presented after the edge. One lock, one release and one hold and
//   one drop per stage per cycle.
//
// Mutations (docs/rtl.md, "Mutations"): built with HSVSIM_MUTANTS, the block has the pin
// mutation_i and each mutation below acts while mutation_i names it (0: none).
//   1 highest free buffer: a lock takes the highest-numbered free buffer, not the lowest;
//   2 Stage 2 ignores Stage 1's holds: Stage 2's hold table sees none of Stage 1's ranges.
//
// Assertions: a release of a buffer that is not locked or is out of range, a lock request
// withdrawn before its ready, a line held by both stages; each stage's hold table has its
// own (rtl/psv_hold_table.sv).

module psv_pool #(
    parameter int unsigned BUFFERS = 16,      // buffers the pool can track
    parameter int unsigned HOLD_ENTRIES = 8,  // ranges each stage can hold at once
    parameter int unsigned LINE_BITS = 32,
    localparam int unsigned BufferBits = $clog2(BUFFERS),
    localparam int unsigned CountBits = $clog2(BUFFERS + 1),
    localparam int unsigned HeldBits = $clog2(HOLD_ENTRIES + 1)
) (
    input logic clk_i,
    input logic rst_ni,
`ifdef HSVSIM_MUTANTS
    input logic [7:0] mutation_i,
`endif
    /* verilator coverage_off */  // configuration: constant out of reset, no toggles to cover
    input logic [CountBits-1:0] cfg_buffers_i,  // buffers in use, 1..BUFFERS
    /* verilator coverage_on */

    input  logic                  lock_valid_i,
    output logic                  lock_ready_o,
    output logic [BufferBits-1:0] lock_buffer_o,
    input  logic                  lock_fault_i,

    input  logic                  release_valid_i,
    output logic                  release_ready_o,
    input  logic [BufferBits-1:0] release_buffer_i,

    input  logic                 s1_hold_valid_i,
    output logic                 s1_hold_ready_o,
    input  logic [LINE_BITS-1:0] s1_hold_first_i,
    input  logic [LINE_BITS-1:0] s1_hold_last_i,
    input  logic                 s1_drop_valid_i,
    input  logic [LINE_BITS-1:0] s1_drop_first_i,
    input  logic                 s2_hold_valid_i,
    output logic                 s2_hold_ready_o,
    input  logic [LINE_BITS-1:0] s2_hold_first_i,
    input  logic [LINE_BITS-1:0] s2_hold_last_i,
    input  logic                 s2_drop_valid_i,
    input  logic [LINE_BITS-1:0] s2_drop_first_i,

    output logic [  BUFFERS-1:0] locked_o,
    output logic [CountBits-1:0] locked_count_o,
    output logic [ HeldBits-1:0] s1_held_o,
    output logic [ HeldBits-1:0] s2_held_o
);

  logic [BUFFERS-1:0] locked_q, early_q;  // early: released by the fault, release pending

  // The buffers a lock may take this cycle: in use, not locked, or released now.
  logic [BUFFERS-1:0] in_use, releasing, lockable;
  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    for (int unsigned b = 0; b < BUFFERS; b++) begin
      in_use[b] = b < 32'(cfg_buffers_i);
    end
  end
  /* verilator coverage_on */
  logic release_of_early, release_fire, lock_fire;
  assign release_ready_o = 1'b1;
  assign release_fire = release_valid_i && release_ready_o;
  assign release_of_early = early_q[release_buffer_i];
  assign releasing = (release_fire && !release_of_early) ?
      (BUFFERS'(1) << release_buffer_i) : '0;
  assign lockable = in_use & ~(locked_q & ~releasing);

`ifdef HSVSIM_MUTANTS
  localparam logic [7:0] MutHighestFreeBuffer = 8'd1;
  localparam logic [7:0] MutStage2IgnoresStage1Holds = 8'd2;
`endif

  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    lock_buffer_o = '0;
    for (int b = BUFFERS - 1; b >= 0; b--) begin
      /* verilator coverage_on */
      if (lockable[b]) lock_buffer_o = BufferBits'(b);
    end
`ifdef HSVSIM_MUTANTS
    if (mutation_i == MutHighestFreeBuffer) begin
      for (int b = 0; b < BUFFERS; b++) begin
        if (lockable[b]) lock_buffer_o = BufferBits'(b);
      end
    end
`endif
  end
  assign lock_ready_o = |lockable;
  assign lock_fire = lock_valid_i && lock_ready_o;

  logic [BUFFERS-1:0] locking;
  assign locking = (lock_fire && !lock_fault_i) ? (BUFFERS'(1) << lock_buffer_o) : '0;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      locked_q <= '0;
      early_q  <= '0;
    end else begin
      locked_q <= (locked_q & ~releasing) | locking;
      if (release_fire && release_of_early) early_q[release_buffer_i] <= 1'b0;
      if (lock_fire && lock_fault_i) early_q[lock_buffer_o] <= 1'b1;
    end
  end

  assign locked_o = locked_q;
  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    locked_count_o = '0;
    for (int unsigned b = 0; b < BUFFERS; b++) begin
      locked_count_o = locked_count_o + CountBits'(locked_q[b]);
    end
  end
  /* verilator coverage_on */

  // The line interlock: each stage's held ranges (rtl/psv_hold_table.sv), each checked
  // against the other's; when both ask for a common line, Stage 2 has it.
  logic [HOLD_ENTRIES-1:0] s1_valid, s2_valid;
  logic [HOLD_ENTRIES*LINE_BITS-1:0] s1_first, s1_last, s2_first, s2_last;
  logic requests_overlap;
  logic [HOLD_ENTRIES-1:0] s1_valid_seen_by_s2;
`ifdef HSVSIM_MUTANTS
  assign s1_valid_seen_by_s2 = mutation_i == MutStage2IgnoresStage1Holds ? '0 : s1_valid;
`else
  assign s1_valid_seen_by_s2 = s1_valid;
`endif
  assign requests_overlap = s1_hold_valid_i && s2_hold_valid_i &&
      s1_hold_first_i <= s2_hold_last_i && s2_hold_first_i <= s1_hold_last_i;

  psv_hold_table #(
      .STAGE(1),
      .ENTRIES(HOLD_ENTRIES),
      .LINE_BITS(LINE_BITS)
  ) stage1_table (
      .clk_i,
      .rst_ni,
      .hold_valid_i(s1_hold_valid_i),
      .hold_ready_o(s1_hold_ready_o),
      .hold_first_i(s1_hold_first_i),
      .hold_last_i(s1_hold_last_i),
      .hold_block_i(requests_overlap && s2_hold_ready_o),
      .drop_valid_i(s1_drop_valid_i),
      .drop_first_i(s1_drop_first_i),
      .other_valid_i(s2_valid),
      .other_first_i(s2_first),
      .other_last_i(s2_last),
      .entry_valid_o(s1_valid),
      .entry_first_o(s1_first),
      .entry_last_o(s1_last),
      .held_o(s1_held_o)
  );

  psv_hold_table #(
      .STAGE(2),
      .ENTRIES(HOLD_ENTRIES),
      .LINE_BITS(LINE_BITS)
  ) stage2_table (
      .clk_i,
      .rst_ni,
      .hold_valid_i(s2_hold_valid_i),
      .hold_ready_o(s2_hold_ready_o),
      .hold_first_i(s2_hold_first_i),
      .hold_last_i(s2_hold_last_i),
      .hold_block_i(1'b0),
      .drop_valid_i(s2_drop_valid_i),
      .drop_first_i(s2_drop_first_i),
      .other_valid_i(s1_valid_seen_by_s2),
      .other_first_i(s1_first),
      .other_last_i(s1_last),
      .entry_valid_o(s2_valid),
      .entry_first_o(s2_first),
      .entry_last_o(s2_last),
      .held_o(s2_held_o)
  );

  // Assertions (docs/rtl.md): each stops the run with this block, the time and its label.
`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      release_of_unlocked :
      assert (!release_fire || release_of_early ||
              (release_buffer_i < BufferBits'(cfg_buffers_i) && locked_q[release_buffer_i]))
      else $error("psv_pool: release of buffer %0d, which is not locked", release_buffer_i);
    end
  end

  // The interlock's purpose: no line is held by both stages. shared[e]: Stage 1's entry e
  // shares a line with one of Stage 2's.
  logic [HOLD_ENTRIES-1:0] shared;
  always_comb begin
    shared = '0;
    for (int unsigned e = 0; e < HOLD_ENTRIES; e++) begin
      for (int unsigned f = 0; f < HOLD_ENTRIES; f++) begin
        if (s1_valid[e] && s2_valid[f] && s1_first[e*LINE_BITS+:LINE_BITS] <=
            s2_last[f*LINE_BITS+:LINE_BITS] && s2_first[f*LINE_BITS+:LINE_BITS] <=
            s1_last[e*LINE_BITS+:LINE_BITS]) begin
          shared[e] = 1'b1;
        end
      end
    end
  end
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      line_held_by_both :
      assert (shared == '0)
      else $error("psv_pool: a PSV line is held by both stages");
    end
  end

  lock_valid_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      lock_valid_i && !lock_ready_o |=> lock_valid_i)
  else $error("psv_pool: lock request withdrawn before it was served");
  /* verilator coverage_on */
`endif

endmodule
