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
//                         accepted.  A drop and a hold of one stage in one cycle: the hold
//                         may take the dropped range's entry and its lines.
//   locked_o, locked_count_o, s1_held_o, s2_held_o  observation of the state registers.
//
// Reset: rst_ni low at a rising edge clears every lock and hold (synchronous).
//
// Latency
//   Every transfer takes effect at its rising edge: zero cycles from the transfer, one
//   cycle from a request presented after the edge. One lock, one release and one hold and
//   one drop per stage per cycle.
//
// Assertions: a release of a buffer that is not locked or is out of range, a drop of a
// range the stage does not hold, a line held twice by one stage, a hold into a full table,
// a range with last before first, a valid withdrawn (or its data changed) before its ready.

module psv_pool #(
    parameter int unsigned BUFFERS = 16,      // buffers the pool can track
    parameter int unsigned HOLD_ENTRIES = 8,  // ranges each stage can hold at once
    parameter int unsigned LINE_BITS = 32,
    localparam int unsigned BufferBits = $clog2(BUFFERS),
    localparam int unsigned CountBits = $clog2(BUFFERS + 1),
    localparam int unsigned SlotBits = $clog2(HOLD_ENTRIES),
    localparam int unsigned HeldBits = $clog2(HOLD_ENTRIES + 1)
) (
    input logic clk_i,
    input logic rst_ni,
    input logic [CountBits-1:0] cfg_buffers_i,  // buffers in use, 1..BUFFERS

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
  always_comb begin
    for (int unsigned b = 0; b < BUFFERS; b++) begin
      in_use[b] = b < 32'(cfg_buffers_i);
    end
  end
  logic release_of_early, release_fire, lock_fire;
  assign release_ready_o = 1'b1;
  assign release_fire = release_valid_i && release_ready_o;
  assign release_of_early = early_q[release_buffer_i];
  assign releasing = (release_fire && !release_of_early) ?
      (BUFFERS'(1) << release_buffer_i) : '0;
  assign lockable = in_use & ~(locked_q & ~releasing);

  always_comb begin
    lock_buffer_o = '0;
    for (int b = BUFFERS - 1; b >= 0; b--) begin
      if (lockable[b]) lock_buffer_o = BufferBits'(b);
    end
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
  always_comb begin
    locked_count_o = '0;
    for (int unsigned b = 0; b < BUFFERS; b++) begin
      locked_count_o = locked_count_o + CountBits'(locked_q[b]);
    end
  end

  // The line interlock: each stage's held ranges, compared with the other's requests.
  logic [1:0][LINE_BITS-1:0] hold_first, hold_last, drop_first;
  logic [1:0] hold_valid, hold_ready, drop_valid, other_holds, own_holds, table_full;
  logic requests_overlap;  // both stages ask for a common line
  assign hold_valid = {s2_hold_valid_i, s1_hold_valid_i};
  assign hold_first = {s2_hold_first_i, s1_hold_first_i};
  assign hold_last = {s2_hold_last_i, s1_hold_last_i};
  assign drop_valid = {s2_drop_valid_i, s1_drop_valid_i};
  assign drop_first = {s2_drop_first_i, s1_drop_first_i};
  assign s1_hold_ready_o = hold_ready[0];
  assign s2_hold_ready_o = hold_ready[1];

  logic [1:0][HOLD_ENTRIES-1:0] held_valid_q;
  logic [1:0][HOLD_ENTRIES-1:0][LINE_BITS-1:0] held_first_q, held_last_q;
  // Per stage: the entry its drop clears this cycle, the entries a hold may take (a
  // dropping one included), the first of them.
  logic [1:0][HOLD_ENTRIES-1:0] drop_match, vacant;
  logic [1:0] drop_found;
  logic [1:0][SlotBits-1:0] free_slot;

  // Whether the held range e of stage t shares a line with stage s's request.
  function automatic logic overlaps(int t, int e, int s);
    return held_first_q[t][e] <= hold_last[s] && hold_first[s] <= held_last_q[t][e];
  endfunction

  always_comb begin
    for (int s = 0; s < 2; s++) begin
      other_holds[s] = 1'b0;
      own_holds[s] = 1'b0;
      for (int e = 0; e < HOLD_ENTRIES; e++) begin
        drop_match[s][e] = drop_valid[s] && held_valid_q[s][e] && held_first_q[s][e] == drop_first[s];
        vacant[s][e] = !held_valid_q[s][e] || drop_match[s][e];
        if (held_valid_q[1-s][e] && overlaps(1 - s, e, s)) other_holds[s] = 1'b1;
        if (!vacant[s][e] && overlaps(s, e, s)) own_holds[s] = 1'b1;
      end
      drop_found[s] = |drop_match[s];
      table_full[s] = !(|vacant[s]);
      free_slot[s]  = '0;
      for (int e = HOLD_ENTRIES - 1; e >= 0; e--) begin
        if (vacant[s][e]) free_slot[s] = SlotBits'(e);
      end
      hold_ready[s] = !other_holds[s] && !table_full[s];
    end
    requests_overlap = hold_valid[0] && hold_valid[1] && hold_first[0] <= hold_last[1] &&
        hold_first[1] <= hold_last[0];
    if (requests_overlap && hold_ready[1]) hold_ready[0] = 1'b0;
  end

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      held_valid_q <= '0;
      held_first_q <= '0;
      held_last_q  <= '0;
    end else begin
      for (int s = 0; s < 2; s++) begin
        // One match at most: a stage never holds a line twice (asserted below). A hold
        // may take the entry dropped in the same cycle: its assignment comes last.
        for (int e = 0; e < HOLD_ENTRIES; e++) begin
          if (drop_match[s][e]) held_valid_q[s][e] <= 1'b0;
        end
        if (hold_valid[s] && hold_ready[s]) begin
          held_valid_q[s][free_slot[s]] <= 1'b1;
          held_first_q[s][free_slot[s]] <= hold_first[s];
          held_last_q[s][free_slot[s]]  <= hold_last[s];
        end
      end
    end
  end

  always_comb begin
    s1_held_o = '0;
    s2_held_o = '0;
    for (int e = 0; e < HOLD_ENTRIES; e++) begin
      s1_held_o = s1_held_o + HeldBits'(held_valid_q[0][e]);
      s2_held_o = s2_held_o + HeldBits'(held_valid_q[1][e]);
    end
  end

  // Assertions (docs/rtl.md): each stops the run with this block, the time and its label.
`ifndef SYNTHESIS
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      release_of_unlocked :
      assert (!release_fire || release_of_early ||
              (release_buffer_i < BufferBits'(cfg_buffers_i) && locked_q[release_buffer_i]))
      else $error("psv_pool: release of buffer %0d, which is not locked", release_buffer_i);
      for (int s = 0; s < 2; s++) begin
        drop_of_unheld :
        assert (!drop_valid[s] || drop_found[s])
        else $error("psv_pool: stage %0d drops lines from %0h, which it does not hold", s + 1,
                    drop_first[s]);
        hold_of_held :
        assert (!hold_valid[s] || !hold_ready[s] || !own_holds[s])
        else $error("psv_pool: stage %0d holds a line of %0h..%0h twice", s + 1, hold_first[s],
                    hold_last[s]);
        hold_backwards :
        assert (!hold_valid[s] || hold_first[s] <= hold_last[s])
        else $error("psv_pool: stage %0d holds lines %0h..%0h, last before first", s + 1,
                    hold_first[s], hold_last[s]);
        hold_into_full_table :
        assert (!hold_valid[s] || !table_full[s] || other_holds[s])
        else $error("psv_pool: stage %0d holds more than %0d lines", s + 1, HOLD_ENTRIES);
      end
    end
  end

  // The interlock's purpose: no line is held by both stages. shared[e]: Stage 1's entry e
  // shares a line with one of Stage 2's.
  logic [HOLD_ENTRIES-1:0] shared;
  always_comb begin
    shared = '0;
    for (int e = 0; e < HOLD_ENTRIES; e++) begin
      for (int f = 0; f < HOLD_ENTRIES; f++) begin
        if (held_valid_q[0][e] && held_valid_q[1][f] && held_first_q[0][e] <= held_last_q[1][f] &&
            held_first_q[1][f] <= held_last_q[0][e]) shared[e] = 1'b1;
      end
    end
  end
  line_held_by_both :
  assert property (@(posedge clk_i) disable iff (!rst_ni) shared == '0)
  else $error("psv_pool: a PSV line is held by both stages");

  lock_valid_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      lock_valid_i && !lock_ready_o |=> lock_valid_i)
  else $error("psv_pool: lock request withdrawn before it was served");
  s1_hold_valid_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      s1_hold_valid_i && !s1_hold_ready_o |=> s1_hold_valid_i &&
      s1_hold_first_i == $past(s1_hold_first_i) && s1_hold_last_i == $past(s1_hold_last_i))
  else $error("psv_pool: Stage 1's hold request changed before it was served");
  s2_hold_valid_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      s2_hold_valid_i && !s2_hold_ready_o |=> s2_hold_valid_i &&
      s2_hold_first_i == $past(s2_hold_first_i) && s2_hold_last_i == $past(s2_hold_last_i))
  else $error("psv_pool: Stage 2's hold request changed before it was served");
`endif

endmodule
