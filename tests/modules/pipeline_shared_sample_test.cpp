// The 2x2 shared sample point (stage1.shared_sample, paper Section 5.1): four tiles share one
// PSV stencil at their shared corner. H and H+DB must still give the golden model's shadow
// mask, pixel for pixel, at tile sizes 4, 8 and 16; the PSV buffers hold a quarter of the
// entries. (The stencil buffer may differ where a tile that golden takes from its own sample
// becomes a boundary tile here, docs/hardware.md; the mask may not.)

#include <gtest/gtest.h>

#include "stimuli/walkthrough.h"
#include "support/pipeline_check.h"
#include "support/test_frames.h"

namespace hsvsim::test {
namespace {

std::vector<golden::Frame> frames() {
  std::vector<golden::Frame> f;
  for (const char* scene : {"knights", "simple"}) {
    stimuli::SceneDescription s = stimuli::resolveScene(scene);
    // Odd tile counts at every tile size: the last column and row of groups are partial.
    s.width = 328;
    s.height = 264;
    f.push_back(stimuli::Walkthrough(s).frame(0));
  }
  for (std::uint64_t seed = 201; seed <= 224; ++seed) {
    f.push_back(randomFrame(seed, 328, 264));
    f.back().index = static_cast<std::uint32_t>(seed);
  }
  return f;
}

void checkSharedSample(std::uint32_t tile_size) {
  config::PipelineConfig c;
  c.frame.tile_size = tile_size;
  c.stage1.shared_sample = true;
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, false, false);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const char* key : {"h", "hdb"}) {
    EXPECT_GT(statistic(run, std::string(key) + ".stage2", "stencil_tiles_read"), 0) << key;
  }
}

TEST(PipelineSharedSample, TileSize4MatchesGoldenMask) {
  checkSharedSample(4);
}

TEST(PipelineSharedSample, TileSize8MatchesGoldenMask) {
  checkSharedSample(8);
}

TEST(PipelineSharedSample, TileSize16MatchesGoldenMask) {
  checkSharedSample(16);
}

}  // namespace
}  // namespace hsvsim::test
