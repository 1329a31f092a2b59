#pragma once
// The low-resolution rasterizer: visits the tiles a triangle may touch, in row order.

#include <algorithm>
#include <cmath>

#include "golden/pixel_coverage.h"
#include "golden/raster_triangle.h"
#include "golden/tile_grid.h"
#include "golden/tile_tests.h"

namespace hsvsim::golden {

// The triangle's edges as segments running upwards, with their slopes, for the x-extent
// of the triangle within horizontal slabs.
class SlabExtents {
 public:
  explicit SlabExtents(const RasterTriangle& t) {
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      Edge& e = edges_[i];
      e.ax = t.x[i], e.ay = t.y[i], e.bx = t.x[j], e.by = t.y[j];
      if (e.ay > e.by) std::swap(e.ax, e.bx), std::swap(e.ay, e.by);
      e.slope = e.by > e.ay ? (e.bx - e.ax) / (e.by - e.ay) : 0.0;
    }
  }

  // The x-extent, in sub-pixel units, of the triangle's part within the slab
  // y0 <= y <= y1 (sub-pixel units), widened by one pixel against rounding; false when
  // the triangle misses the slab.
  bool extent(double y0, double y1, double& xmin, double& xmax) const {
    xmin = INFINITY;
    xmax = -INFINITY;
    for (const Edge& e : edges_) {
      if (e.by < y0 || e.ay > y1) continue;
      // Clip the edge to the slab; a horizontal edge keeps both ends.
      const double lo_x = e.ay < y0 ? e.ax + (y0 - e.ay) * e.slope : e.ax;
      const double hi_x = e.by > y1 ? e.ax + (y1 - e.ay) * e.slope : e.bx;
      xmin = std::min(xmin, std::min(lo_x, hi_x));
      xmax = std::max(xmax, std::max(lo_x, hi_x));
    }
    if (xmin > xmax) return false;
    xmin -= kSubpixelOne;
    xmax += kSubpixelOne;
    return true;
  }

 private:
  struct Edge {
    double ax, ay, bx, by, slope;
  };
  Edge edges_[3];
};

// floor(x) for |x| well inside the int64 range: std::floor without SSE4.1 is a long
// sequence.
inline std::int64_t floorToInt(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return static_cast<double>(i) > x ? i - 1 : i;
}

// A tile the traversal found the triangle may touch.
struct TouchedTile {
  std::int32_t index;
  PixelRect rect;
  RectCoverage coverage;
  const DepthRowBound* depth_row;  // classifyDepth's part shared by the tile row

  DepthRelation classify(float zmin, float zmax) const {
    return classifyDepth(*depth_row, rect.x0, rect.x1 - 1, zmin, zmax);
  }
};

// How the rectangle a tile is tested over relates to its pixels.
enum class TileRect : std::uint8_t {
  Own,                 // the tile's pixel centres
  GrownToGroupCorner,  // plus the neighbouring pixel column and row toward the corner the
                       // tile shares with the other three tiles of its 2x2 group
};

// Pixels [lo, hi) of tile index i along one axis of `extent` pixels, grown by one toward
// the 2x2 group's shared corner when `grown`.
inline void testSpan(std::int32_t i, std::int32_t tile_size, std::int32_t extent, bool grown,
                     std::int32_t& lo, std::int32_t& hi) {
  lo = i * tile_size;
  hi = std::min(lo + tile_size, extent);
  if (!grown) return;
  if (i % 2 == 0)
    ++hi;
  else
    --lo;
}

// The rectangle tile (tx, ty) is tested over: its pixels, or with GrownToGroupCorner one
// pixel more toward its 2x2 group's shared corner (it may reach past the screen's edge).
inline PixelRect testRect(const TileGrid& grid, std::int32_t tx, std::int32_t ty, TileRect kind) {
  const bool grown = kind == TileRect::GrownToGroupCorner;
  PixelRect r;
  testSpan(tx, grid.tileSize(), grid.width(), grown, r.x0, r.x1);
  testSpan(ty, grid.tileSize(), grid.height(), grown, r.y0, r.y1);
  return r;
}

// Calls fn(const TouchedTile&) for every tile whose test rectangle (pixel-centre rectangle,
// grown with GrownToGroupCorner) the triangle may intersect (RectRowTest), with the
// triangle's coverage of it; TouchedTile::rect is that test rectangle. Degenerate triangles
// are visited too: they take part in Stage 1's tests. Each tile row only looks at the tiles
// under the triangle's span there, and computes what its tiles share once.
template <TileRect kRect = TileRect::Own, typename Fn>
inline void forEachTouchedTile(const TileGrid& grid, const RasterTriangle& t, Fn&& fn) {
  constexpr bool kGrown = kRect == TileRect::GrownToGroupCorner;
  PixelRect tiles = grid.tilesCovering(t.touch_bounds);
  if (kGrown) {
    // A tile's grown rectangle reaches one pixel into its neighbours.
    tiles = {std::max(0, tiles.x0 - 1), std::max(0, tiles.y0 - 1),
             std::min(grid.tilesX(), tiles.x1 + 1), std::min(grid.tilesY(), tiles.y1 + 1)};
  }
  const std::int32_t ts = grid.tileSize(), width = grid.width();
  const std::int32_t grow = kGrown ? 1 : 0;
  // Tile tx's test rectangle spans pixel centres [tx*ts - grow, tx*ts + ts - 1 + grow]
  // (sub-pixel units: shifted by kSubpixelBits), so floor((x - reach) / span) is the first
  // tile that can reach x; ts is a power of two, and so is span.
  const int span_shift = tileSizeShift(ts) + kSubpixelBits;
  const std::int64_t reach_left = static_cast<std::int64_t>(ts - 1 + grow) << kSubpixelBits;
  const std::int64_t reach_right = static_cast<std::int64_t>(grow) << kSubpixelBits;
  const SlabExtents slabs(t);
  for (std::int32_t ty = tiles.y0; ty < tiles.y1; ++ty) {
    const std::int32_t below = kGrown && ty % 2 == 1 ? 1 : 0, above = kGrown && ty % 2 == 0 ? 1 : 0;
    const double slab_y0 = static_cast<double>(pixelCentre(ty * ts - below));
    const double slab_y1 = static_cast<double>(pixelCentre(ty * ts + ts - 1 + above));
    double xmin, xmax;
    if (!slabs.extent(slab_y0, slab_y1, xmin, xmax)) continue;
    // Floor division by the power-of-two span: GCC and Clang shift signed values
    // arithmetically.
    const std::int32_t tx0 = std::max<std::int32_t>(
        tiles.x0, static_cast<std::int32_t>((floorToInt(xmin) - reach_left) >> span_shift));
    const std::int32_t tx1 = std::min<std::int32_t>(
        tiles.x1 - 1, static_cast<std::int32_t>((floorToInt(xmax) + reach_right) >> span_shift));
    if (tx0 > tx1) continue;
    const PixelRect first = testRect(grid, tx0, ty, kRect);
    const RectRowTest row_test(t, first.y0, first.y1 - 1);
    if (row_test.missesRow()) continue;
    const DepthRowBound depth_row = depthRowBound(t, first.y0, first.y1 - 1);
    const std::int32_t row_index = grid.tileIndex(0, ty);
    for (std::int32_t tx = tx0; tx <= tx1; ++tx) {
      // testRect(grid, tx, ty, kRect), with the row's part taken from the first tile.
      PixelRect rect{0, first.y0, 0, first.y1};
      testSpan(tx, ts, width, kGrown, rect.x0, rect.x1);
      const RectTest test = row_test.test(rect.x0, rect.x1 - 1);
      if (test.may_intersect) fn(TouchedTile{row_index + tx, rect, test.coverage, &depth_row});
    }
  }
}

}  // namespace hsvsim::golden
