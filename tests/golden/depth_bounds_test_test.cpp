// DB's two depth-bounds tests (golden/depth_bounds_test.h) give the same stencil and the
// same processed pixels; the pixel test rejects no tile and reads the depth of every pixel
// BF reads, so its Z accesses equal BF's, as the paper's Table 1 shows for DB.

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

FrameResult render(const FrameContext& ctx, Algorithm algorithm, DepthBoundsTest test) {
  return renderShadows(ctx, {algorithm, 8, kDefaultClearBlockPixels, test});
}

TEST(DepthBoundsTest, NamesParseBack) {
  for (DepthBoundsTest t : {DepthBoundsTest::Tile, DepthBoundsTest::Pixel}) {
    EXPECT_EQ(parseDepthBoundsTest(depthBoundsTestName(t)), t);
  }
  EXPECT_FALSE(parseDepthBoundsTest("tiles"));
}

TEST(DepthBoundsTest, PixelTestReadsBruteForcesDepthAndProcessesTheTileTestsPixels) {
  std::uint64_t tiles_rejected_by_tile_test = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE(seed);
    const Frame frame = test::randomFrame(seed, 176, 144);
    const FrameContext ctx(frame);
    const FrameResult bf = render(ctx, Algorithm::BruteForce, DepthBoundsTest::Tile);
    const FrameResult tile = render(ctx, Algorithm::DepthBounds, DepthBoundsTest::Tile);
    const FrameResult pixel = render(ctx, Algorithm::DepthBounds, DepthBoundsTest::Pixel);
    EXPECT_EQ(pixel.shadow_mask, bf.shadow_mask);
    EXPECT_EQ(pixel.stencil.value, tile.stencil.value);
    const Counters &b = bf.counters, &t = tile.counters, &p = pixel.counters;
    EXPECT_EQ(p.shadow_pixels_processed, t.shadow_pixels_processed);
    EXPECT_EQ(p.shadow_stencil_writes, t.shadow_stencil_writes);
    EXPECT_EQ(p.shadow_z_reads, b.shadow_z_reads);
    EXPECT_EQ(p.triangle_tiles_bounds_rejected, 0u);
    EXPECT_EQ(p.triangle_tiles_zcull, b.triangle_tiles_zcull);
    EXPECT_EQ(p.shadow_z_reads, p.shadow_pixels_processed + p.shadow_pixels_bounds_rejected);
    tiles_rejected_by_tile_test += t.triangle_tiles_bounds_rejected;
  }
  // The frames exercise the difference: the tile test rejected tiles the pixel test reads.
  EXPECT_GT(tiles_rejected_by_tile_test, 0u);
}

}  // namespace
}  // namespace hsvsim::golden
