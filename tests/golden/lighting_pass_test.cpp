// H's lighting pass reads per-pixel stencil only in the boundary tiles of the combined
// shadow (Section 4.1.2): where a tile's stencil values hold both clear and not clear. A tile
// wholly in shadow whose values differ (two overlapping volumes) is decided by Smin / Smax.

#include <algorithm>
#include <cstdint>

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "golden/stencil_op.h"
#include "golden/tile_grid.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

struct TileCensus {
  std::uint64_t boundary_pixels = 0;       // covered pixels of tiles holding clear and not clear
  std::uint64_t shadowed_mixed_tiles = 0;  // tiles wholly in shadow with differing values
};

// From H's resolved stencil, which holds the per-pixel values wherever a tile is not uniform.
TileCensus census(const FrameResult& h, const DepthBuffer& depth, const TileGrid& grid) {
  TileCensus t;
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      const PixelRect r = grid.tileRect(tx, ty);
      std::uint8_t lo = 255, hi = 0;
      std::uint64_t covered = 0;
      for (std::int32_t py = r.y0; py < r.y1; ++py) {
        for (std::int32_t px = r.x0; px < r.x1; ++px) {
          lo = std::min(lo, h.stencil.at(px, py)), hi = std::max(hi, h.stencil.at(px, py));
          covered += depth.at(px, py) < 1.0f;
        }
      }
      if (lo == kStencilClear && hi != kStencilClear) t.boundary_pixels += covered;
      if (lo != kStencilClear && lo != hi && covered > 0) ++t.shadowed_mixed_tiles;
    }
  }
  return t;
}

TEST(LightingPass, HierarchicalReadsStencilOnlyWhereTheShadowTermIsMixed) {
  for (const std::uint64_t seed : {55u, 56u, 57u}) {
    const Frame frame = test::randomFrame(seed, 144, 112);
    const FrameContext ctx(frame);
    const TileGrid grid(frame.width, frame.height, 8);
    const FrameResult bf = renderShadows(ctx, {Algorithm::BruteForce, 8});
    for (const Algorithm a : {Algorithm::Hierarchical, Algorithm::HierarchicalBounds}) {
      const FrameResult h = renderShadows(ctx, {a, 8});
      ASSERT_EQ(h.shadow_mask, bf.shadow_mask) << seed;
      const TileCensus t = census(h, ctx.depth, grid);
      EXPECT_EQ(h.counters.lighting_stencil_reads, t.boundary_pixels)
          << "seed " << seed << " " << algorithmLabel(a);
      EXPECT_EQ(h.counters.lighting_pixels, bf.counters.lighting_pixels);
    }
  }
}

// The frames above must hold the case the rule is about, or the test could not fail on the
// weaker rule (read every tile whose Smin differs from Smax).
TEST(LightingPass, TheTestFramesHoldShadowedTilesWithDifferingCounts) {
  std::uint64_t mixed = 0;
  for (const std::uint64_t seed : {55u, 56u, 57u}) {
    const Frame frame = test::randomFrame(seed, 144, 112);
    const FrameContext ctx(frame);
    const FrameResult h = renderShadows(ctx, {Algorithm::Hierarchical, 8});
    mixed += census(h, ctx.depth, TileGrid(frame.width, frame.height, 8)).shadowed_mixed_tiles;
  }
  EXPECT_GT(mixed, 0u);
}

}  // namespace
}  // namespace hsvsim::golden
