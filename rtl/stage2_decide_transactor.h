#pragma once
// Stage 2's pair decision as RTL (rtl/stage2_decide.sv, Verilated) behind the decider
// interface (modules/tile_decider.h), for rtl.stage2_decide (docs/rtl.md). A call, made by
// Stage 2's thread at its own time, puts the pair (or a tile's stencil range) on the
// block's pins at the next falling edge of the pipeline's clock and returns with the block's
// registered answer just after the rising edge that takes it: one cycle a pair, as the TLM
// stage spends at stage2.tiles_per_clock = 1. The clock runs only during a call, driven by
// the calling thread, which is always Stage 2's; a channel's valid stays up from one call
// to the next on it (no edge comes between) and drops at the first edge of the other's.

#include <cstdint>
#include <memory>
#include <string>

#include <systemc>

#include "config/pipeline_config.h"
#include "modules/tile_decider.h"
#include "rtl/block_build.h"
#include "rtl/gated_clock.h"
#include "tlm/fault.h"

namespace hsvsim::rtl {

class Stage2DecideTransactor : public sc_core::sc_module, public modules::TileDecider {
 public:
  // `mutation`: the run's armed fault; an RTL mutation of this block (modules/rtl_mutations.h)
  // runs its mutants. `code_coverage`: run the block Verilated with coverage
  // (rtl/block_build.h).
  Stage2DecideTransactor(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
                         mem::ArmedFault mutation = nullptr, bool code_coverage = false);
  ~Stage2DecideTransactor() override;

  modules::TileDecision decide(const modules::TileDecisionInputs& in) override;
  modules::MinMax minMax(std::uint8_t lo, std::uint8_t hi) override;
  bool clocked() const override { return true; }
  // The block's two reset cycles, as the other blocks' (rtl/gated_clock.h); a call before
  // them makes them first. Every pin is driven by the calling thread (Stage 2's).
  void start() override;
  void traceSignals(sc_core::sc_trace_file* file, const std::string& scope) const override;

 private:
  // Drives the falling edge (the caller has set the inputs' signals), takes the rising edge
  // and waits for the block's registers to show it.
  void cycle();

  GatedClock clock_;
  sc_core::sc_signal<bool> rst_n_, one_bit_;
  sc_core::sc_signal<bool> pair_valid_, pair_ready_, first_, boundary_, full_shadow_in_;
  sc_core::sc_signal<std::uint32_t> psv_stencil_, smin_in_, relation_;
  sc_core::sc_signal<bool> classified_, forced_, zfail_, fault_fs_, fault_skip_;
  sc_core::sc_signal<bool> decision_valid_, decision_ready_, clear_first_, full_shadow_out_,
      fs_set_at_first_, uniform_, force_, per_pixel_, counted_;
  sc_core::sc_signal<std::uint32_t> path_, uniform_value_;
  sc_core::sc_signal<bool> range_valid_, range_ready_, minmax_valid_, minmax_ready_;
  sc_core::sc_signal<std::uint32_t> range_lo_, range_hi_, smin_out_, smax_out_;
  // The block in the build rtl/block_build.h names, its pins bound to the signals above.
  template <class Block>
  std::unique_ptr<sc_core::sc_module> bindBlock(std::unique_ptr<Block> block);
  BlockBuild block_;
  bool reset_ = false;
  sc_core::sc_time last_rise_;
};

}  // namespace hsvsim::rtl
