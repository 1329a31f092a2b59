#pragma once
// The low-resolution rasterizer: visits the tiles a triangle may touch, in row order.

#include "golden/raster_triangle.h"
#include "golden/tile_grid.h"
#include "golden/tile_tests.h"

namespace hsvsim::golden {

// Calls fn(tile_index, rect) for every tile whose pixel-centre rectangle the triangle may
// intersect. Degenerate triangles are visited too: they take part in Stage 1's tests.
template <typename Fn>
inline void forEachTouchedTile(const TileGrid& grid, const RasterTriangle& t, Fn&& fn) {
  const PixelRect tiles = grid.tilesCovering(t.touch_bounds);
  for (std::int32_t ty = tiles.y0; ty < tiles.y1; ++ty) {
    for (std::int32_t tx = tiles.x0; tx < tiles.x1; ++tx) {
      const PixelRect rect = grid.tileRect(tx, ty);
      if (mayIntersectRect(t, rect)) fn(grid.tileIndex(tx, ty), rect);
    }
  }
}

}  // namespace hsvsim::golden
