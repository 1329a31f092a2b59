// stage2_decide: Stage 2's decision for one (triangle, tile) pair of H and H+DB (paper,
// Appendix A), and the Smin / Smax encoding of a tile after per-pixel work; the RTL twin of
// modules/tile_decision.h (docs/rtl.md).
//
// Function
//   A pair: at the tile's first visit in the volume its `first` bit is cleared and its FS
//   bit set from Smin (FS: nothing more to do in the tile). Otherwise, before the volume's
//   classification is complete every tile is rasterized per pixel; after it, a boundary
//   tile is, a tile in shadow takes Smin = Smax from the PSV stencil, a lit tile is left
//   alone, and a tile rasterized early goes on per pixel. zmin / zmax cull a per-pixel
//   pair whose triangle lies on the tile's uncounted side.
//   A range: Smin and Smax of a tile from its lowest and highest stencil value.
//   cfg_one_bit_i selects the 1-bit encoding of Section 5.1 (whether nonzero).
//
// Interface (valid/ready: a transfer happens at a rising edge with valid and ready high;
// valid, once high, stays high with its data until the transfer)
//   pair_*      the pair's inputs; fault_fs / fault_skip arm the fs-too-often and
//               stage2-skips-tile faults for this pair.
//   decision_*  the decision, in pair order; path as modules::Stage2Path.
//   range_*     a tile's lowest and highest stencil value.
//   minmax_*    its Smin and Smax, in range order.
//
// Reset: rst_ni low at a rising edge empties both registers (synchronous).
//
// Latency: one cycle on each channel, one transfer per channel per cycle (a pipeline
// register per channel, refilled in the cycle it empties).
//
// Mutations (docs/rtl.md, "Mutations"): built with HSVSIM_MUTANTS, the block has the pin
// mutation_i and each mutation below acts while mutation_i names it (0: none).
//   1 flipped comparison: the PSV stencil's test flipped, a tile in shadow taken for lit and
//     a lit one for in shadow;
//   2 per-pixel when lit: a lit tile decided per pixel as well;
//   3 boundary from PSV stencil: a boundary tile in shadow taken from the PSV stencil;
//   4 ignores ready: both registers refilled while their answer waits for its ready.
//
// Assertions: a decision or a Smin / Smax changed before its ready, a pair withdrawn before
// its ready, a per-pixel decision off a per-pixel path, a tile taken from the PSV stencil
// that is a boundary tile or whose volume is not yet classified.

module stage2_decide (
    input logic clk_i,
    input logic rst_ni,
`ifdef HSVSIM_MUTANTS
    input logic [7:0] mutation_i,
`endif
    /* verilator coverage_off */  // configuration: constant out of reset, no toggles to cover
    input logic cfg_one_bit_i,
    /* verilator coverage_on */

    input  logic       pair_valid_i,
    output logic       pair_ready_o,
    input  logic       pair_first_i,
    input  logic       pair_boundary_i,
    input  logic [7:0] pair_psv_stencil_i,
    input  logic       pair_full_shadow_i,
    input  logic [7:0] pair_smin_i,
    input  logic       pair_classified_i,
    input  logic       pair_forced_i,
    input  logic       pair_zfail_i,      // the volume's method: Z-fail (else Z-pass)
    input  logic [1:0] pair_relation_i,   // 0 behind, 1 in front, 2 straddles
    input  logic       pair_fault_fs_i,
    input  logic       pair_fault_skip_i,

    output logic       decision_valid_o,
    input  logic       decision_ready_i,
    output logic       decision_clear_first_o,
    output logic       decision_full_shadow_o,
    output logic       decision_fs_set_at_first_o,
    output logic [2:0] decision_path_o,
    output logic       decision_uniform_o,
    output logic [7:0] decision_uniform_value_o,
    output logic       decision_force_o,
    output logic       decision_per_pixel_o,
    output logic       decision_counted_o,

    input  logic       range_valid_i,
    output logic       range_ready_o,
    input  logic [7:0] range_lo_i,
    input  logic [7:0] range_hi_i,

    output logic       minmax_valid_o,
    input  logic       minmax_ready_i,
    output logic [7:0] minmax_smin_o,
    output logic [7:0] minmax_smax_o
);

  typedef enum logic [2:0] {
    PathFsSkip = 3'd0,
    PathFromPsvStencil = 3'd1,
    PathLit = 3'd2,
    PathZCulled = 3'd3,
    PathPerPixelBoundary = 3'd4,
    PathPerPixelUnclassified = 3'd5
  } path_e;

  localparam logic [1:0] RelationBehind = 2'd0;
  localparam logic [1:0] RelationInFront = 2'd1;

`ifdef HSVSIM_MUTANTS
  localparam logic [7:0] MutFlippedComparison = 8'd1;
  localparam logic [7:0] MutPerPixelWhenLit = 8'd2;
  localparam logic [7:0] MutBoundaryFromPsvStencil = 8'd3;
  localparam logic [7:0] MutIgnoresReady = 8'd4;
`endif

  typedef struct packed {
    logic       clear_first;
    logic       full_shadow;
    logic       fs_set_at_first;
    path_e      path;
    logic       uniform;
    logic [7:0] uniform_value;
    logic       force_early;
    logic       per_pixel;
    logic       counted;
  } decision_t;

  function automatic logic [7:0] encode(input logic [7:0] stencil, input logic one_bit);
    encode = one_bit ? {7'd0, stencil != 8'd0} : stencil;
  endfunction

  // The decision of the pair on the inputs, as a function of them alone.
  decision_t next;
  logic counted, culled, fs;
  /* verilator coverage_off */  // statements of always_comb: counted once, at the first evaluation
  always_comb begin
    /* verilator coverage_on */
    counted = pair_relation_i == (pair_zfail_i ? RelationBehind : RelationInFront);
    culled = pair_relation_i == (pair_zfail_i ? RelationInFront : RelationBehind);
    fs = pair_first_i ? (pair_smin_i != 8'd0 || pair_fault_fs_i) : pair_full_shadow_i;
    next = '0;
    next.clear_first = pair_first_i;
    next.fs_set_at_first = pair_first_i && fs;
    next.full_shadow = fs;
    next.counted = counted;
    if (fs) begin
      next.path = PathFsSkip;
`ifdef HSVSIM_MUTANTS
    end else if (pair_classified_i &&
                 (!pair_boundary_i || mutation_i == MutBoundaryFromPsvStencil) &&
                 ((pair_psv_stencil_i != 8'd0) != (mutation_i == MutFlippedComparison))) begin
`else
    end else if (pair_classified_i && !pair_boundary_i && pair_psv_stencil_i != 8'd0) begin
`endif
      next.path = PathFromPsvStencil;
      next.uniform = 1'b1;
      next.uniform_value = encode(pair_psv_stencil_i, cfg_one_bit_i);
      next.full_shadow = 1'b1;
    end else if (pair_classified_i && !pair_boundary_i && !pair_forced_i) begin
      next.path = PathLit;
`ifdef HSVSIM_MUTANTS
      next.per_pixel = mutation_i == MutPerPixelWhenLit;
`endif
    end else begin
      next.force_early = !pair_classified_i;
      if (culled) begin
        next.path = PathZCulled;
      end else begin
        next.path = pair_boundary_i ? PathPerPixelBoundary : PathPerPixelUnclassified;
        next.per_pixel = !pair_fault_skip_i;
      end
    end
  end

  // The decision register: refilled in the cycle it empties.
  decision_t decision_q;
  logic decision_valid_q;
`ifdef HSVSIM_MUTANTS
  assign pair_ready_o = !decision_valid_q || decision_ready_i || mutation_i == MutIgnoresReady;
`else
  assign pair_ready_o = !decision_valid_q || decision_ready_i;
`endif
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      decision_valid_q <= 1'b0;
      decision_q <= '0;
    end else if (pair_ready_o) begin
      decision_valid_q <= pair_valid_i;
      if (pair_valid_i) decision_q <= next;
    end
  end
  assign decision_valid_o = decision_valid_q;
  assign decision_clear_first_o = decision_q.clear_first;
  assign decision_full_shadow_o = decision_q.full_shadow;
  assign decision_fs_set_at_first_o = decision_q.fs_set_at_first;
  assign decision_path_o = decision_q.path;
  assign decision_uniform_o = decision_q.uniform;
  assign decision_uniform_value_o = decision_q.uniform_value;
  assign decision_force_o = decision_q.force_early;
  assign decision_per_pixel_o = decision_q.per_pixel;
  assign decision_counted_o = decision_q.counted;

  // The Smin / Smax register.
  logic minmax_valid_q;
  logic [7:0] smin_q, smax_q;
`ifdef HSVSIM_MUTANTS
  assign range_ready_o = !minmax_valid_q || minmax_ready_i || mutation_i == MutIgnoresReady;
`else
  assign range_ready_o = !minmax_valid_q || minmax_ready_i;
`endif
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      minmax_valid_q <= 1'b0;
      smin_q <= '0;
      smax_q <= '0;
    end else if (range_ready_o) begin
      minmax_valid_q <= range_valid_i;
      if (range_valid_i) begin
        smin_q <= encode(range_lo_i, cfg_one_bit_i);
        smax_q <= encode(range_hi_i, cfg_one_bit_i);
      end
    end
  end
  assign minmax_valid_o = minmax_valid_q;
  assign minmax_smin_o = smin_q;
  assign minmax_smax_o = smax_q;

  // Assertions (docs/rtl.md): each stops the run with this block, the time and its label.
`ifndef SYNTHESIS
  /* verilator coverage_off */  // the assertions: checkers, not the design
  decision_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      decision_valid_o && !decision_ready_i |=> decision_valid_o && $stable(decision_q))
  else $error("stage2_decide: a decision changed before it was taken");
  minmax_held :
  assert property (@(posedge clk_i) disable iff (!rst_ni)
      minmax_valid_o && !minmax_ready_i |=> minmax_valid_o && $stable(smin_q) && $stable(smax_q))
  else $error("stage2_decide: a Smin / Smax changed before it was taken");
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      per_pixel_on_its_path :
      assert (!decision_valid_q || !decision_q.per_pixel ||
              decision_q.path == PathPerPixelBoundary ||
              decision_q.path == PathPerPixelUnclassified)
      else $error("stage2_decide: per-pixel work decided on path %0d", decision_q.path);
      shadow_only_when_classified :
      assert (!pair_valid_i || !pair_ready_o || next.path != PathFromPsvStencil ||
              (pair_classified_i && !pair_boundary_i))
      else $error("stage2_decide: a boundary or unclassified tile taken from the PSV stencil");
      pair_valid_held :
      assert (!$past(pair_valid_i && !pair_ready_o) || pair_valid_i)
      else $error("stage2_decide: a pair withdrawn before it was taken");
    end
  end
  /* verilator coverage_on */
`endif

endmodule
