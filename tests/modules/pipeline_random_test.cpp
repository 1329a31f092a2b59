// The whole pipeline against the golden model on fixed-seed random frames (Z-fail and
// Z-pass volumes, w = 0 vertices, near-plane crossings, open edges): stencil buffer,
// shadow mask and every counter equal for all four algorithms.

#include <gtest/gtest.h>

#include "support/pipeline_check.h"
#include "support/test_frames.h"

namespace hsvsim::test {
namespace {

std::vector<golden::Frame> randomFrames() {
  std::vector<golden::Frame> frames;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    frames.push_back(randomFrame(seed, 160, 128));
    frames.back().index = static_cast<std::uint32_t>(seed);
  }
  return frames;
}

TEST(PipelineRandom, AllAlgorithmsMatchGoldenBitForBit) {
  const auto frames = randomFrames();
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames, hw::PipelineConfig{}, true);
  ASSERT_TRUE(run.completed) << run.failure;
  // The frames exercise the model: per-pixel work and the traffic classes of each algorithm.
  for (const testbench::TlmAlgorithmRun& a : run.algorithms) {
    const std::string label(golden::algorithmLabel(a.algorithm));
    std::uint64_t pixels = 0;
    for (const testbench::TlmFrame& f : a.frames) pixels += f.counters.shadow_pixels_processed;
    EXPECT_GT(pixels, 0u) << label;
    EXPECT_GT(dramBytes(a, mem::TrafficClass::Stencil), 0u) << label;
    EXPECT_GT(dramBytes(a, mem::TrafficClass::Depth), 0u) << label;
    const bool h = golden::isHierarchical(a.algorithm);
    EXPECT_EQ(dramBytes(a, mem::TrafficClass::Psv) > 0, h) << label;
    EXPECT_EQ(dramBytes(a, mem::TrafficClass::DelayStream) > 0, h) << label;
  }
}

TEST(PipelineRandom, TileSize4MatchesGolden) {
  hw::PipelineConfig config;
  config.tile_size = 4;
  const testbench::TlmRun run = runAndCheckAgainstGolden(randomFrames(), config, true);
  ASSERT_TRUE(run.completed) << run.failure;
}

TEST(PipelineRandom, TileSize32MatchesGolden) {
  hw::PipelineConfig config;
  config.tile_size = 32;
  const testbench::TlmRun run = runAndCheckAgainstGolden(randomFrames(), config, true);
  ASSERT_TRUE(run.completed) << run.failure;
}

}  // namespace
}  // namespace hsvsim::test
