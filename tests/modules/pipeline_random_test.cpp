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
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames, config::PipelineConfig{}, true);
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
  // BF and DB read the tiles of the next triangles ahead; where a triangle before them
  // wrote such a tile back, Stage 2's copy was used, and the frames still match golden.
  EXPECT_GT(statistic(run, "bf.stage2", "tiles_forwarded"), 0.0);
  EXPECT_GT(statistic(run, "db.stage2", "tiles_forwarded"), 0.0);
}

// The DRAM bytes of each class against the ideal counts (docs/accounting.md): the delay
// stream carries exactly the encoded bytes; cache fills and write-backs of the other classes
// never exceed the units' tile and entry accesses, and are there when those are.
TEST(PipelineRandom, DramBytesAreConsistentWithTheIdealCounts) {
  const auto frames = randomFrames();
  config::PipelineConfig config;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames, config, true);
  ASSERT_TRUE(run.completed) << run.failure;
  const double tile_bytes = static_cast<double>(config.frame.tile_size * config.frame.tile_size);
  const double line = config.memory.caches.psv.line_bytes;
  for (const testbench::TlmAlgorithmRun& a : run.algorithms) {
    const std::string key(golden::algorithmKey(a.algorithm));
    golden::Counters total;
    for (const testbench::TlmFrame& f : a.frames) total += f.counters;
    EXPECT_EQ(dramBytes(a, mem::TrafficClass::DelayStream),
              total.delay_stream_bytes_written + total.delay_stream_bytes_read)
        << key;
    const double read = statistic(run, key + ".stage2", "stencil_tiles_read");
    const double written = statistic(run, key + ".stage2", "stencil_tiles_written");
    EXPECT_GT(read, 0) << key;
    EXPECT_LE(static_cast<double>(dramBytes(a, mem::TrafficClass::Stencil)),
              (read + written) * tile_bytes)
        << key;
    EXPECT_LE(static_cast<double>(dramBytes(a, mem::TrafficClass::Depth)), read * tile_bytes * 2)
        << key;
    EXPECT_LE(static_cast<double>(dramBytes(a, mem::TrafficClass::Lighting)),
              statistic(run, key + ".lighting", "stencil_tiles_read") * tile_bytes)
        << key;
    EXPECT_LE(dramBytes(a, mem::TrafficClass::Psv),
              static_cast<double>(total.psv_reads + total.psv_writes + total.psv_clears) * line)
        << key;
    EXPECT_EQ(static_cast<double>(dramBytes(a, mem::TrafficClass::DepthPrepass)),
              static_cast<double>(frames.size() * 20 * 16) * tile_bytes * 4 / 2)
        << key << ": one compressed write per tile of the 160x128 frame";
  }
}

TEST(PipelineRandom, TileSize4MatchesGolden) {
  config::PipelineConfig config;
  config.frame.tile_size = 4;
  const testbench::TlmRun run = runAndCheckAgainstGolden(randomFrames(), config, true);
  ASSERT_TRUE(run.completed) << run.failure;
}

TEST(PipelineRandom, TileSize32MatchesGolden) {
  config::PipelineConfig config;
  config.frame.tile_size = 32;
  const testbench::TlmRun run = runAndCheckAgainstGolden(randomFrames(), config, true);
  ASSERT_TRUE(run.completed) << run.failure;
}

}  // namespace
}  // namespace hsvsim::test
