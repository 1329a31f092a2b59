// The whole pipeline against the golden model on fixed-seed random frames: stencil buffer,
// shadow mask and every counter equal for all four algorithms.

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "support/test_frames.h"
#include "testbench/scoreboard.h"
#include "testbench/tlm_run.h"

namespace hsvsim::testbench {
namespace {

TEST(PipelineRandom, AllAlgorithmsMatchGoldenBitForBit) {
  std::vector<golden::Frame> frames;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    frames.push_back(test::randomFrame(seed, 160, 128));
    frames.back().index = static_cast<std::uint32_t>(seed);
  }
  hw::PipelineConfig config;
  std::uint64_t checked = 0;
  const TlmRun run = runTlmModel(
      frames, {golden::kAllAlgorithms.begin(), golden::kAllAlgorithms.end()}, config,
      [&](std::size_t i, golden::Algorithm alg, const hw::FrameWork& work) {
        const golden::FrameContext ctx(frames[i]);
        const golden::FrameResult expected = golden::renderShadows(ctx, {alg, config.tile_size});
        const FrameCheck check = checkFrame(ctx, expected, work.result, true);
        EXPECT_TRUE(check.exact) << check.message;
        golden::Counters exp = expected.counters, act = work.result.counters;
        golden::forEachCounter(exp, [&](const char* name, golden::CounterUnit, const char*,
                                        std::uint64_t& v) {
          std::uint64_t actual = 0;
          golden::forEachCounter(act, [&](const char* n, golden::CounterUnit, const char*,
                                          std::uint64_t& a) {
            if (std::string(n) == name) actual = a;
          });
          EXPECT_EQ(actual, v) << "frame " << i << " " << golden::algorithmLabel(alg) << " "
                               << name;
        });
        ++checked;
      });
  ASSERT_TRUE(run.completed) << run.failure;
  EXPECT_EQ(checked, frames.size() * 4);
  // The frames exercise the model: per-pixel work, and traffic of every class it has.
  auto dram = [](const TlmAlgorithmRun& a, mem::TrafficClass c) {
    std::uint64_t bytes = 0;
    for (const TlmFrame& f : a.frames) {
      bytes += f.dram_read[static_cast<std::size_t>(c)] + f.dram_written[static_cast<std::size_t>(c)];
    }
    return bytes;
  };
  for (const TlmAlgorithmRun& a : run.algorithms) {
    std::uint64_t pixels = 0;
    for (const TlmFrame& f : a.frames) pixels += f.counters.shadow_pixels_processed;
    EXPECT_GT(pixels, 0u) << golden::algorithmLabel(a.algorithm);
    EXPECT_GT(dram(a, mem::TrafficClass::Stencil), 0u);
    EXPECT_GT(dram(a, mem::TrafficClass::Depth), 0u);
    EXPECT_GT(dram(a, mem::TrafficClass::Lighting), 0u);
    const bool h = golden::isHierarchical(a.algorithm);
    EXPECT_EQ(dram(a, mem::TrafficClass::Psv) > 0, h) << golden::algorithmLabel(a.algorithm);
    EXPECT_EQ(dram(a, mem::TrafficClass::DelayStream) > 0, h);
    std::printf("%s: %llu pixels, stencil %llu B, z %llu B, psv %llu B, ds %llu B, %s\n",
                std::string(golden::algorithmLabel(a.algorithm)).c_str(),
                (unsigned long long)pixels, (unsigned long long)dram(a, mem::TrafficClass::Stencil),
                (unsigned long long)dram(a, mem::TrafficClass::Depth),
                (unsigned long long)dram(a, mem::TrafficClass::Psv),
                (unsigned long long)dram(a, mem::TrafficClass::DelayStream),
                a.frames.back().times.lighting_end.to_string().c_str());
  }
}

}  // namespace
}  // namespace hsvsim::testbench
