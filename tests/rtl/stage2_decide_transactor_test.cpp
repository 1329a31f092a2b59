// Stage 2's pair decision as RTL (rtl/stage2_decide.sv) behind its transactor, against the
// TLM twin's function (modules/tile_decision.h): every input combination the decision reads,
// with and without the armed faults, decided alike in both Smin / Smax encodings, one pair
// a clock; the Smin / Smax encoding of stencil ranges; and the block's handshake assertions,
// provoked on its pins.

#include <functional>
#include <type_traits>

#include <gtest/gtest.h>

#include "Vstage2_decide.h"
#include "Vstage2_decide__mutants.h"
#include "modules/rtl_mutations.h"
#include "modules/tile_decision.h"
#include "rtl/stage2_decide_transactor.h"
#include "support/pin_bench.h"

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

// The block alone on pins a test drives (tests/support/pin_bench.h): as designed, or its
// mutants with `mutation` acting. Each pair is a lit tile's; the sink holds its ready low.
template <class Block>
class DecidePins : public test::PinBenchClock {
 public:
  sc_core::sc_signal<bool> one_bit{"one_bit"}, pair_valid{"pair_valid"}, pair_ready{"pair_ready"},
      first{"first"}, boundary{"boundary"}, full_shadow_in{"full_shadow_in"},
      classified{"classified"}, forced{"forced"}, zfail{"zfail"}, fault_fs{"fault_fs"},
      fault_skip{"fault_skip"};
  sc_core::sc_signal<std::uint32_t> psv_stencil{"psv_stencil"}, smin_in{"smin_in"},
      relation{"relation"};
  sc_core::sc_signal<bool> decision_valid{"decision_valid"}, decision_ready{"decision_ready"},
      clear_first{"clear_first"}, full_shadow_out{"full_shadow_out"},
      fs_set_at_first{"fs_set_at_first"}, uniform{"uniform"}, force{"force"},
      per_pixel{"per_pixel"}, counted{"counted"};
  sc_core::sc_signal<std::uint32_t> path{"path"}, uniform_value{"uniform_value"};
  sc_core::sc_signal<bool> range_valid{"range_valid"}, range_ready{"range_ready"},
      minmax_valid{"minmax_valid"}, minmax_ready{"minmax_ready"};
  sc_core::sc_signal<std::uint32_t> range_lo{"range_lo"}, range_hi{"range_hi"},
      smin_out{"smin_out"}, smax_out{"smax_out"}, mutation{"mutation"};
  Block block{"block"};

  explicit DecidePins(const sc_core::sc_module_name& name, std::uint32_t mutant = 0)
      : test::PinBenchClock(name) {
    if constexpr (std::is_same_v<Block, Vstage2_decide__mutants>) block.mutation_i(mutation);
    mutation.write(mutant);
    block.clk_i(clk);
    block.rst_ni(rst_n);
    block.cfg_one_bit_i(one_bit);
    block.pair_valid_i(pair_valid);
    block.pair_ready_o(pair_ready);
    block.pair_first_i(first);
    block.pair_boundary_i(boundary);
    block.pair_psv_stencil_i(psv_stencil);
    block.pair_full_shadow_i(full_shadow_in);
    block.pair_smin_i(smin_in);
    block.pair_classified_i(classified);
    block.pair_forced_i(forced);
    block.pair_zfail_i(zfail);
    block.pair_relation_i(relation);
    block.pair_fault_fs_i(fault_fs);
    block.pair_fault_skip_i(fault_skip);
    block.decision_valid_o(decision_valid);
    block.decision_ready_i(decision_ready);
    block.decision_clear_first_o(clear_first);
    block.decision_full_shadow_o(full_shadow_out);
    block.decision_fs_set_at_first_o(fs_set_at_first);
    block.decision_path_o(path);
    block.decision_uniform_o(uniform);
    block.decision_uniform_value_o(uniform_value);
    block.decision_force_o(force);
    block.decision_per_pixel_o(per_pixel);
    block.decision_counted_o(counted);
    block.range_valid_i(range_valid);
    block.range_ready_o(range_ready);
    block.range_lo_i(range_lo);
    block.range_hi_i(range_hi);
    block.minmax_valid_o(minmax_valid);
    block.minmax_ready_i(minmax_ready);
    block.minmax_smin_o(smin_out);
    block.minmax_smax_o(smax_out);
    classified.write(true);
  }
};

using DesignPins = DecidePins<Vstage2_decide>;
using MutantPins = DecidePins<Vstage2_decide__mutants>;

// The first pair fills the decision register; the second waits for the sink and is withdrawn.
TEST(Stage2DecideRtl, APairWithdrawnBeforeItIsTakenFailsTheBlocksAssertion) {
  DesignPins pins("pins");
  test::expectAssertion<DesignPins>(
      pins, [](DesignPins& p, int cycle) { p.pair_valid.write(cycle < 2); }, "pair_valid_held",
      "a pair withdrawn before it was taken");
}

// The mutant that refills its registers without their ready (kStage2DecideIgnoresReady):
// the pipeline's transactor takes every answer at once, so only a sink held back shows it.
TEST(Stage2DecideRtl, ADecisionReplacedBeforeItIsTakenFailsTheBlocksAssertion) {
  MutantPins pins("pins", modules::kStage2DecideIgnoresReady);
  test::expectAssertion<MutantPins>(
      pins,
      [](MutantPins& p, int cycle) {
        p.pair_valid.write(cycle < 3);
        p.psv_stencil.write(cycle);  // from cycle 1 on, in shadow: another decision
      },
      "decision_held", "a decision changed before it was taken");
}

TEST(Stage2DecideRtl, ASminSmaxReplacedBeforeItIsTakenFailsTheBlocksAssertion) {
  MutantPins pins("pins", modules::kStage2DecideIgnoresReady);
  test::expectAssertion<MutantPins>(
      pins,
      [](MutantPins& p, int cycle) {
        p.range_valid.write(cycle < 3);
        p.range_lo.write(cycle);
        p.range_hi.write(cycle + 1);
      },
      "minmax_held", "a Smin / Smax changed before it was taken");
}

// Reached in the pipeline too, where the check against decideTile names it first.
TEST(Stage2DecideRtl, APerPixelDecisionOffItsPathFailsTheBlocksAssertion) {
  MutantPins pins("pins", modules::kStage2DecidePerPixelWhenLit.number);
  test::expectAssertion<MutantPins>(
      pins,
      [](MutantPins& p, int cycle) {
        p.decision_ready.write(true);
        p.pair_valid.write(cycle == 0);
      },
      "per_pixel_on_its_path", "per-pixel work decided on path 2");
}

}  // namespace
}  // namespace hsvsim::rtl
