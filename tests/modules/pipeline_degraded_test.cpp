// Degraded configurations stay bit-exact against the golden model, and the degradation
// shows in the statistics: a delay stream too small for the volumes (Stage 2 starts before
// the classification is complete), a pool of one PSV buffer (Stage 1 stalls at every BSV
// while Stage 2 holds it), a 64-byte PSV cache (misses on nearly every entry), all three at
// once, PSV lines of 4 and of 4096 bytes, the 1-bit Smin / Smax encoding, and PSV clear
// blocks of one tile and of 128x128 pixels.

#include <gtest/gtest.h>

#include <fstream>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "stimuli/stream_reader.h"
#include "stimuli/walkthrough.h"
#include "support/pipeline_check.h"
#include "support/test_frames.h"

namespace hsvsim::test {
namespace {

std::vector<golden::Frame> frames() {
  return knightsAndRandomFrames(108);
}

std::uint64_t overflowed(const testbench::TlmAlgorithmRun& a) {
  std::uint64_t n = 0;
  for (const testbench::TlmFrame& f : a.frames) n += f.volumes_overflowed;
  return n;
}

config::PipelineConfig tinyDelayStream() {
  config::PipelineConfig c;
  c.memory.delay_stream_bytes = 1024;
  return c;
}

TEST(PipelineDegraded, OneKilobyteDelayStreamOverflowsAndStaysExact) {
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), tinyDelayStream(), true);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const char* key : {"h", "hdb"}) {
    const std::string stage2 = std::string(key) + ".stage2";
    EXPECT_GT(statistic(run, stage2, "volumes_overflowed"), 0) << key;
    EXPECT_GT(statistic(run, stage2, "pairs_before_classification"), 0) << key;
    EXPECT_GT(statistic(run, std::string(key) + ".delay_stream", "full_waits"), 0) << key;
    EXPECT_LE(statistic(run, std::string(key) + ".delay_stream", "max_occupancy"), 1024) << key;
  }
  for (const auto& a : run.algorithms) {
    EXPECT_EQ(overflowed(a) > 0, golden::isHierarchical(a.algorithm));
  }
}

TEST(PipelineDegraded, OnePsvBufferStallsStage1AndStaysExact) {
  config::PipelineConfig c;
  c.memory.psv_buffers = 1;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, true);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const char* key : {"h", "hdb"}) {
    EXPECT_GT(statistic(run, std::string(key) + ".psv_pool", "stalls"), 0) << key;
    EXPECT_EQ(statistic(run, std::string(key) + ".psv_pool", "max_locked"), 1) << key;
    EXPECT_GT(statistic(run, std::string(key) + ".stage1", "stalled_time"), 0) << key;
  }
}

TEST(PipelineDegraded, SixtyFourBytePsvCacheMissesAndStaysExact) {
  config::PipelineConfig c;
  c.memory.caches.psv.size_bytes = 64;
  c.memory.caches.psv.ways = 1;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, true);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const char* key : {"h", "hdb"}) {
    const std::string cache = std::string(key) + ".memory.psv_cache";
    const double misses = statistic(run, cache, "read_misses");
    const double hits = statistic(run, cache, "read_hits");
    EXPECT_GT(misses, 0) << key;
    EXPECT_GT(statistic(run, cache, "writebacks"), 0) << key;
    // One line of 32 entries: most entry reads of a volume's scattered tiles miss.
    EXPECT_GT(misses / (hits + misses), 0.2) << key;
  }
}

// The PSV line registers at the ends of the line sizes, each with the 1 KB delay stream so
// that Stage 1 and Stage 2 work on the same PSV buffer: 4-byte lines (two entries, about one
// cache access per pair) and 4096-byte lines (this frame size's whole PSV buffer, 2560
// bytes, in one line: every clear of a block flushes the register).
TEST(PipelineDegraded, FourBytePsvLinesStayExact) {
  config::PipelineConfig c = tinyDelayStream();
  c.memory.caches.psv.line_bytes = 4;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, true);
  ASSERT_TRUE(run.completed) << run.failure;
  EXPECT_GT(statistic(run, "h.stage2", "volumes_overflowed"), 0);
  const double stage1_pairs = statistic(run, "h.stage1", "pairs");
  EXPECT_GT(stage1_pairs, 0);
  // Stage 1 alone reads a line for at least every second pair.
  EXPECT_GE(statistic(run, "h.memory.psv_cache", "read_hits") +
                statistic(run, "h.memory.psv_cache", "read_misses"),
            stage1_pairs / 2);
}

TEST(PipelineDegraded, WholeBufferPsvLinesStayExact) {
  config::PipelineConfig c = tinyDelayStream();
  c.memory.caches.psv.line_bytes = 4096;
  c.memory.caches.psv.size_bytes = 16384;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, true);
  ASSERT_TRUE(run.completed) << run.failure;
  EXPECT_GT(statistic(run, "h.stage2", "volumes_overflowed"), 0);
  // Every line access moves 4096 bytes; far fewer accesses than pairs.
  EXPECT_LT(statistic(run, "h.memory.psv_cache", "read_hits") +
                statistic(run, "h.memory.psv_cache", "read_misses"),
            statistic(run, "h.stage1", "pairs") / 4);
}

TEST(PipelineDegraded, EveryBufferTooSmallStillCompletesExactly) {
  config::PipelineConfig c = tinyDelayStream();
  c.memory.psv_buffers = 1;
  c.memory.caches.psv.size_bytes = 64;
  c.memory.caches.psv.ways = 1;
  c.pipeline.fifo_depth = 1;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, true);
  ASSERT_TRUE(run.completed) << run.failure;
  EXPECT_GT(statistic(run, "h.stage2", "volumes_overflowed"), 0);
  EXPECT_GT(statistic(run, "h.psv_pool", "stalls"), 0);
}

// Regression: in powerplant's frame 4 at 1280x1024 two volumes overflow the 1 MB delay
// stream. A tile that only triangles before the end of the classification reached kept its
// per-pixel result (prior stencil + the volume's count) although Stage 1 found it fully in
// shadow, where golden sets it to the PSV stencil: 89 pixels held 2 instead of 1. Stage 2
// now takes such tiles from the PSV stencil at ESV.
TEST(PipelineDegraded, OverflowedShadowTilesTakeThePsvStencil) {
  const stimuli::Walkthrough walk(stimuli::resolveScene("powerplant"));
  const std::vector<golden::Frame> f{walk.frame(4)};
  const testbench::TlmRun run = runAndCheckAgainstGolden(f, config::PipelineConfig{}, true, true,
                                                         {golden::Algorithm::Hierarchical});
  ASSERT_TRUE(run.completed) << run.failure;
  EXPECT_EQ(statistic(run, "h.stage2", "volumes_overflowed"), 2);
}

// Regression (hsvsim verify, seed 173, shrunk): with a 64-byte delay stream this volume's
// first triangle reaches Stage 2 before Stage 1 has classified the volume. Loosely timed,
// once memory calls keep to the quantum, a stage can give the other its turn between loading
// a PSV line and writing it back: Stage 2 wrote back a copy of the line loaded before Stage 1
// marked tile (2, 7) boundary, then took the tile from the PSV stencil, and 45 pixels held 1
// instead of 0. The stages' line interlock now holds a line in both timing modes.
TEST(PipelineDegraded, Stage2NeverWritesBackALineStage1ChangedMeanwhile) {
  const std::string stream = testing::TempDir() + "stage2_stale_psv_line.hsvs";
  std::ofstream(stream) << "hsvs 1\n"
                           "frame 173 22 99\n"
                           "camera 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n"
                           "light 0 0 0 1\n"
                           "bsv 0 zpass\n"
                           "sv -1 1 -0 1 1 -1 0 1 2 1 -0 1\n"
                           "sv 1 -1 0 1 -1 1 -0 1 0 1 -0 1\n"
                           "sv 0.6875 -1.0625 0.125 0.8125 0.125 1.5 -0.3125 1.1875 1.125 -0.75 "
                           "0.25 0.8125\n"
                           "esv\n"
                           "end_frame\n";
  config::PipelineConfig c;
  c.memory.delay_stream_bytes = 64;
  const testbench::TlmRun run = runAndCheckAgainstGolden(stimuli::readStream(stream), c, true, true,
                                                         {golden::Algorithm::Hierarchical});
  ASSERT_TRUE(run.completed) << run.failure;
  EXPECT_EQ(statistic(run, "h.stage2", "volumes_overflowed"), 1);
}

TEST(PipelineDegraded, OneBitSminSmaxGivesTheSameShadowMask) {
  config::PipelineConfig c;
  c.stage2.smin_smax_bits = 1;
  // The stencil buffer of uniform tiles resolves to 0 / 1; the shadow mask, the shadow pass's
  // work and the lighting pass's reads (the 8-bit range decides the same tiles) must not
  // change.
  const std::vector<golden::Frame> f = frames();
  const testbench::TlmRun run = runAndCheckAgainstGolden(f, c, false, false);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const auto& a : run.algorithms) {
    if (!golden::isHierarchical(a.algorithm)) continue;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const golden::Counters eight_bit =
          golden::renderShadows(golden::FrameContext(f[i]), {a.algorithm, 8}).counters;
      EXPECT_EQ(a.frames[i].counters.lighting_stencil_reads, eight_bit.lighting_stencil_reads)
          << golden::algorithmKey(a.algorithm) << " frame " << i;
    }
  }
}

// The PSV clears the run made, against golden's with 32x32-pixel blocks; the run's own
// counters are checked against golden with its block size by runAndCheckAgainstGolden.
void expectClearsAgainstDefaultBlock(std::uint32_t clear_block_pixels, bool more) {
  config::PipelineConfig c;
  c.stage1.clear_block_pixels = clear_block_pixels;
  const std::vector<golden::Frame> f = frames();
  const testbench::TlmRun run = runAndCheckAgainstGolden(f, c, true);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const auto& a : run.algorithms) {
    if (!golden::isHierarchical(a.algorithm)) continue;
    std::uint64_t clears = 0, default_clears = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      clears += a.frames[i].counters.psv_clears;
      default_clears +=
          golden::renderShadows(golden::FrameContext(f[i]), {a.algorithm, 8}).counters.psv_clears;
    }
    EXPECT_GT(default_clears, 0u);
    if (more) {
      EXPECT_GT(clears, default_clears) << golden::algorithmKey(a.algorithm);
    } else {
      EXPECT_LT(clears, default_clears) << golden::algorithmKey(a.algorithm);
    }
  }
}

TEST(PipelineDegraded, ClearBlocksOfOneTileClearMoreAndStayExact) {
  expectClearsAgainstDefaultBlock(8, true);
}

TEST(PipelineDegraded, ClearBlocksOf128PixelsClearFewerAndStayExact) {
  expectClearsAgainstDefaultBlock(128, false);
}

// A longer vertex history: the ring holds the same triangles in fewer bytes (a wider header,
// fewer vertices), Stage 2 gets them back bit for bit, and every counter is golden's with the
// same history.
TEST(PipelineDegraded, DelayStreamHistoryOf256StaysExactAndTakesFewerBytes) {
  config::PipelineConfig c;
  c.delay_stream.history_entries = 256;
  const std::vector<golden::Frame> f = frames();
  const testbench::TlmRun run =
      runAndCheckAgainstGolden(f, c, true, true, {golden::Algorithm::Hierarchical});
  ASSERT_TRUE(run.completed) << run.failure;
  std::uint64_t bytes = 0, default_bytes = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    bytes += run.algorithms[0].frames[i].counters.delay_stream_bytes_written;
    default_bytes +=
        golden::renderShadows(golden::FrameContext(f[i]), {golden::Algorithm::Hierarchical, 8})
            .counters.delay_stream_bytes_written;
  }
  EXPECT_LT(bytes, default_bytes);
  EXPECT_EQ(dramBytes(run.algorithms[0], mem::TrafficClass::DelayStream), 2 * bytes);
}

}  // namespace
}  // namespace hsvsim::test
