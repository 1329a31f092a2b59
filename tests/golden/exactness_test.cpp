// DB, H and H+DB give BF's shadow mask pixel for pixel on fixed-seed random frames, at
// every tile size, with Z-fail and Z-pass volumes and the adversarial corner cases of the
// procedural generator (pixel-centre and tile-corner vertices, edge-on walls, degenerate
// and edge-aligned triangles, w = 0 vertices, near and far clipping).

#include <gtest/gtest.h>

#include "golden/shadow_renderer.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

constexpr std::uint32_t kSizes[] = {4, 8, 16, 32};

struct Tally {
  std::uint64_t frames = 0, zfail = 0, zpass = 0, shadowed = 0, boundary = 0, fs = 0;
};

void checkFrames(std::uint64_t first_seed, std::uint64_t count, Tally& tally) {
  for (std::uint64_t seed = first_seed; seed < first_seed + count; ++seed) {
    const Frame f = test::randomFrame(seed, static_cast<std::uint32_t>(48 + seed % 53),
                                      static_cast<std::uint32_t>(40 + seed % 31));
    const FrameContext ctx(f);
    for (const auto& v : f.volumes)
      (v.method == StencilMethod::ZFail ? tally.zfail : tally.zpass)++;
    const std::uint32_t ts = kSizes[seed % 4];
    const FrameResult bf = renderShadows(ctx, {Algorithm::BruteForce, ts});
    tally.shadowed += bf.counters.shadowed_pixels;
    for (Algorithm a :
         {Algorithm::DepthBounds, Algorithm::Hierarchical, Algorithm::HierarchicalBounds}) {
      const FrameResult r = renderShadows(ctx, {a, ts});
      tally.boundary += r.counters.tiles_boundary;
      tally.fs += r.counters.tiles_fs_skipped;
      for (std::size_t p = 0; p < bf.shadow_mask.size(); ++p) {
        ASSERT_EQ(r.shadow_mask[p], bf.shadow_mask[p])
            << algorithmLabel(a) << " seed " << seed << " tile size " << ts << " pixel ("
            << p % f.width << ", " << p / f.width << ")";
      }
    }
    ++tally.frames;
  }
}

TEST(Exactness, TenThousandRandomFramesMatchBruteForce) {
  Tally t;
  checkFrames(1, 10000, t);
  EXPECT_EQ(t.frames, 10000u);
  // The inputs must really exercise what the test claims.
  EXPECT_GT(t.zpass, 1000u);
  EXPECT_GT(t.zfail, 10000u);
  EXPECT_GT(t.shadowed, 1000000u);
  EXPECT_GT(t.boundary, 100000u);
  EXPECT_GT(t.fs, 1000u);
}

}  // namespace
}  // namespace hsvsim::golden
