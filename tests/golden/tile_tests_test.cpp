// Per-tile zmin / zmax and the conservativeness of Stage 1's tile classification.

#include <algorithm>

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/hierarchical_pass.h"
#include "golden/stencil_op.h"
#include "golden/tile_traversal.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

constexpr std::uint32_t kSizes[] = {4, 8, 16, 32};

TEST(TileDepthRange, EqualsMinAndMaxOfStoredDepths) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Frame f = test::randomFrame(seed, static_cast<std::uint32_t>(100 + seed % 37),
                                      static_cast<std::uint32_t>(70 + seed % 29));
    const DepthBuffer depth = renderDepthPrepass(f);
    for (std::uint32_t ts : kSizes) {
      const TileGrid grid(f.width, f.height, ts);
      const TileDepthRange range = computeTileDepthRange(depth, grid);
      for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
        for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
          const PixelRect r = grid.tileRect(tx, ty);
          std::vector<float> values;
          for (std::int32_t py = r.y0; py < r.y1; ++py) {
            for (std::int32_t px = r.x0; px < r.x1; ++px) values.push_back(depth.at(px, py));
          }
          const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
          ASSERT_EQ(range.zmin[grid.tileIndex(tx, ty)], *lo)
              << "seed " << seed << " tile " << tx << "," << ty;
          ASSERT_EQ(range.zmax[grid.tileIndex(tx, ty)], *hi)
              << "seed " << seed << " tile " << tx << "," << ty;
        }
      }
    }
  }
}

// The stencil one volume alone leaves at each pixel, by the per-pixel rasterizer.
StencilBuffer singleVolumeStencil(const PreparedVolume& v, const DepthBuffer& depth) {
  StencilBuffer s(depth.width(), depth.height());
  Counters c;
  for (const RasterTriangle& t : v.triangles) {
    rasterizeStencil(t, t.bounds, v.method, depth, nullptr, s, c);
  }
  return s;
}

TEST(Stage1Classification, NonUniformTilesAreBoundaryAndOthersHoldTheTileValue) {
  std::uint64_t boundary_tiles = 0, proven_tiles = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Frame f = test::randomFrame(seed, static_cast<std::uint32_t>(80 + seed % 41),
                                      static_cast<std::uint32_t>(60 + seed % 23));
    const FrameContext ctx(f);
    const std::uint32_t ts = kSizes[seed % 4];
    const TileGrid grid(f.width, f.height, ts);
    const TileDepthRange range = computeTileDepthRange(ctx.depth, grid);
    for (const PreparedVolume& v : ctx.volumes) {
      const StencilBuffer exact = singleVolumeStencil(v, ctx.depth);
      StencilBuffer scratch(f.width, f.height);
      Counters c;
      TileSelection selection(grid.tilesX(), grid.tilesY(), grid.tileSize());
      ShadowPassTarget target{ctx.depth, range, grid, scratch, c, selection};
      HierarchicalPass pass(grid, false);
      pass.stage1(v, target);
      for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
        for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
          const std::int32_t tile = grid.tileIndex(tx, ty);
          const PixelRect r = grid.tileRect(tx, ty);
          const bool boundary = pass.classified(tile) && pass.psvEntry(tile).boundary;
          if (boundary) {
            ++boundary_tiles;
            continue;
          }
          ++proven_tiles;
          const std::uint8_t tile_value =
              pass.classified(tile) ? pass.psvEntry(tile).stencil : kStencilClear;
          for (std::int32_t py = r.y0; py < r.y1; ++py) {
            for (std::int32_t px = r.x0; px < r.x1; ++px) {
              ASSERT_EQ(exact.at(px, py), tile_value)
                  << "seed " << seed << " volume " << v.id << " tile size " << ts << " tile (" << tx
                  << ", " << ty << ") pixel (" << px << ", " << py << ")";
            }
          }
        }
      }
      pass.finishVolume(target);
    }
  }
  // The test must exercise both outcomes to mean anything.
  EXPECT_GT(boundary_tiles, 1000u);
  EXPECT_GT(proven_tiles, 10000u);
}

// Regression (seed 197): a zero-area triangle on the line y = 59.5, between pixel rows 59
// and 60, closes a Z-pass volume inside tile (4, 7). The traversal used the covered-pixel
// bounds, which are empty for it, so Stage 1 never saw it and missed a boundary tile.
TEST(TileTraversal, VisitsDegenerateTriangleBetweenPixelRows) {
  const std::array<WindowVertex, 3> v = {
      {{-6103, 15232, 0.330153584f}, {7040, 15232, 0.89735055f}, {27136, 15232, 0.891913891f}}};
  const RasterTriangle t = setupTriangle(v, {}, 113, 73);
  EXPECT_TRUE(t.degenerate);
  EXPECT_TRUE(t.bounds.empty());
  const TileGrid grid(113, 73, 8);
  bool visited = false;
  forEachTouchedTile(grid, t, [&](const TouchedTile& touched) {
    visited = visited || touched.index == grid.tileIndex(4, 7);
  });
  EXPECT_TRUE(visited);
  EXPECT_EQ(classifyDepth(t, grid.tileRect(4, 7), 0.632285833f, 0.726180673f),
            DepthRelation::Straddles);
}

// The traversal over rectangles grown toward the 2x2 group corner (the shared sample point
// of Section 5.1) visits every tile whose grown rectangle holds a covered pixel centre or
// whose group corner the triangle covers, and its depth relations hold over the grown
// rectangle.
TEST(TileTraversal, GrownRectanglesAreVisitedAndClassifiedConservatively) {
  std::uint64_t corner_hits = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Frame f = test::randomFrame(seed, static_cast<std::uint32_t>(70 + seed % 37),
                                      static_cast<std::uint32_t>(50 + seed % 29));
    const FrameContext ctx(f);
    const std::uint32_t ts = kSizes[seed % 3];  // 4, 8, 16
    const TileGrid grid(f.width, f.height, ts);
    const TileDepthRange range = computeTileDepthRange(ctx.depth, grid);
    for (const PreparedVolume& v : ctx.volumes) {
      for (const RasterTriangle& t : v.triangles) {
        std::vector<std::uint8_t> visited(grid.tileCount(), 0);
        forEachTouchedTile<TileRect::GrownToGroupCorner>(grid, t, [&](const TouchedTile& tt) {
          visited[tt.index] = 1;
          const DepthRelation rel = tt.classify(range.zmin[tt.index], range.zmax[tt.index]);
          for (std::int32_t py = tt.rect.y0; py < tt.rect.y1; ++py) {
            for (std::int32_t px = tt.rect.x0; px < tt.rect.x1; ++px) {
              if (!t.covers(px, py)) continue;
              const float z = t.depthAt(px, py);
              if (rel == DepthRelation::Behind) {
                ASSERT_GE(z, range.zmax[tt.index]);
              }
              if (rel == DepthRelation::InFront) {
                ASSERT_LT(z, range.zmin[tt.index]);
              }
            }
          }
        });
        for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
          for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
            // On screen only: beyond its edge lie only partial groups, which Stage 1 makes
            // boundary tiles without sampling.
            PixelRect r = testRect(grid, tx, ty, TileRect::GrownToGroupCorner);
            r = {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, grid.width()),
                 std::min(r.y1, grid.height())};
            bool touched = false;
            for (std::int32_t py = r.y0; py < r.y1 && !touched; ++py) {
              for (std::int32_t px = r.x0; px < r.x1 && !touched; ++px) touched = t.covers(px, py);
            }
            const bool complete = tx / 2 * 2 + 1 < grid.tilesX() && ty / 2 * 2 + 1 < grid.tilesY();
            const std::int32_t cx = (tx / 2 * 2 + 1) * grid.tileSize();
            const std::int32_t cy = (ty / 2 * 2 + 1) * grid.tileSize();
            if (complete && t.coversPoint(pixelCentre(cx) - kSubpixelOne / 2,
                                          pixelCentre(cy) - kSubpixelOne / 2)) {
              touched = true;
              ++corner_hits;
            }
            ASSERT_TRUE(!touched || visited[grid.tileIndex(tx, ty)])
                << "seed " << seed << " tile " << tx << "," << ty;
          }
        }
      }
    }
  }
  EXPECT_GT(corner_hits, 1000u);
}

}  // namespace
}  // namespace hsvsim::golden
