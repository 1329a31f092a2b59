// Stage 2's pair decision as RTL (rtl/stage2_decide.sv) behind its transactor, against the
// TLM twin's function (modules/tile_decision.h): every input combination the decision reads,
// with and without the armed faults, decided alike in both Smin / Smax encodings, one pair
// a clock; and the Smin / Smax encoding of stencil ranges.

#include <functional>

#include <gtest/gtest.h>

#include "modules/tile_decision.h"
#include "rtl/stage2_decide_transactor.h"

namespace hsvsim::rtl {
namespace {

using modules::TileDecision;
using modules::TileDecisionInputs;

const sc_core::sc_time kPeriod(2, sc_core::SC_NS);

config::PipelineConfig decideConfig(std::uint32_t bits) {
  config::PipelineConfig c;
  c.pipeline.clock_mhz = 500.0;
  c.stage2.smin_smax_bits = bits;
  return c;
}

// Every combination of the inputs' cases: each flag, stencils and Smin of 0, 1 and 200,
// both methods, the three relations.
std::vector<TileDecisionInputs> allCases() {
  std::vector<TileDecisionInputs> cases;
  const std::uint8_t values[] = {0, 1, 200};
  for (int bits = 0; bits < 64; ++bits) {
    for (std::uint8_t psv : values) {
      for (std::uint8_t smin : values) {
        for (int relation = 0; relation < 3; ++relation) {
          TileDecisionInputs in;
          in.first = bits & 1;
          in.boundary = bits & 2;
          in.full_shadow = bits & 4;
          in.classified = bits & 8;
          in.forced = bits & 16;
          in.method = (bits & 32) ? golden::StencilMethod::ZPass : golden::StencilMethod::ZFail;
          in.psv_stencil = psv;
          in.smin = smin;
          in.relation = static_cast<golden::DepthRelation>(relation);
          in.fault_full_shadow = (relation + psv) % 5 == 0;
          in.fault_skip = (relation + smin) % 3 == 0;
          cases.push_back(in);
        }
      }
    }
  }
  return cases;
}

// A thread of Stage 2's: the script runs in it.
class StageThread : public sc_core::sc_module {
 public:
  StageThread(const sc_core::sc_module_name& name, std::function<void()> script)
      : sc_core::sc_module(name), script_(std::move(script)) {
    SC_HAS_PROCESS(StageThread);
    SC_THREAD(run);
  }

 private:
  void run() { script_(); }
  std::function<void()> script_;
};

bool same(const TileDecision& a, const TileDecision& b) {
  return a.clear_first == b.clear_first && a.full_shadow == b.full_shadow &&
         a.fs_set_at_first == b.fs_set_at_first && a.path == b.path && a.uniform == b.uniform &&
         a.uniform_value == b.uniform_value && a.force == b.force && a.per_pixel == b.per_pixel &&
         a.counted == b.counted;
}

void decidesAsTheTlmTwin(std::uint32_t bits) {
  Stage2DecideTransactor rtl("rtl", decideConfig(bits));
  const std::vector<TileDecisionInputs> cases = allCases();
  std::size_t mismatches = 0, per_pixel = 0, uniform = 0;
  sc_core::sc_time first_at, last_at;
  StageThread stage2("stage2", [&] {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const TileDecision want = modules::decideTile(cases[i], bits);
      const TileDecision got = rtl.decide(cases[i]);
      if (i == 0) first_at = sc_core::sc_time_stamp();
      mismatches += !same(want, got);
      per_pixel += got.per_pixel;
      uniform += got.uniform;
      EXPECT_TRUE(same(want, got)) << "case " << i;
    }
    last_at = sc_core::sc_time_stamp();
    for (int lo = 0; lo < 256; lo += 17) {
      const std::uint8_t l = static_cast<std::uint8_t>(lo);
      const std::uint8_t h = static_cast<std::uint8_t>(255 - lo / 2);
      const modules::MinMax want = modules::encodeMinMax(l, h, bits);
      const modules::MinMax got = rtl.minMax(l, h);
      EXPECT_EQ(got.smin, want.smin) << lo;
      EXPECT_EQ(got.smax, want.smax) << lo;
    }
  });
  sc_core::sc_start();
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(per_pixel, 100u);
  EXPECT_GT(uniform, 100u);
  // One pair a clock, after the reset's two cycles.
  EXPECT_EQ(last_at - first_at, static_cast<double>(cases.size() - 1) * kPeriod);
}

TEST(Stage2DecideRtl, DecidesEveryCaseAsTheTlmTwinWithEightBitSminSmax) {
  decidesAsTheTlmTwin(8);
}

TEST(Stage2DecideRtl, DecidesEveryCaseAsTheTlmTwinWithOneBitSminSmax) {
  decidesAsTheTlmTwin(1);
}

}  // namespace
}  // namespace hsvsim::rtl
