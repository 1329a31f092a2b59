#pragma once
// Who decides Stage 2's pairs (tile_decision.h) for the stage: the TLM twin, a function that
// costs nothing of its own (the stage spends stage2.tiles_per_clock for its pairs), or the
// RTL twin (rtl/stage2_decide_transactor.h), whose calls wait on the block's clock in
// kernel time.

#include <cstdint>
#include <string>

#include <systemc>

#include "modules/tile_decision.h"

namespace hsvsim::modules {

class TileDecider {
 public:
  virtual ~TileDecider() = default;
  virtual TileDecision decide(const TileDecisionInputs& in) = 0;
  virtual MinMax minMax(std::uint8_t lo, std::uint8_t hi) = 0;
  // Whether a call waits on a clock (the caller first brings the kernel to its own time).
  virtual bool clocked() const = 0;
  // Called by the stage's thread as the simulation starts: an RTL twin resets its block then,
  // at the same edges as the other blocks.
  virtual void start() {}
  // The pins of an RTL twin, into a wave file (testbench/wave_trace.h).
  virtual void traceSignals(sc_core::sc_trace_file* /*file*/, const std::string& /*scope*/) const {}
};

class FunctionalTileDecider : public TileDecider {
 public:
  explicit FunctionalTileDecider(std::uint32_t smin_smax_bits) : bits_(smin_smax_bits) {}
  TileDecision decide(const TileDecisionInputs& in) override { return decideTile(in, bits_); }
  MinMax minMax(std::uint8_t lo, std::uint8_t hi) override { return encodeMinMax(lo, hi, bits_); }
  bool clocked() const override { return false; }

 private:
  std::uint32_t bits_;
};

}  // namespace hsvsim::modules
