#pragma once
// The tile level of BF and DB (paper Sections 4.1, 6): which tiles of a triangle go to
// per-pixel work. Shared by the golden model and the hardware's Stage 2.

#include <cstdint>

#include "golden/counters.h"
#include "golden/depth_bounds_test.h"
#include "golden/depth_buffer.h"
#include "golden/frame.h"
#include "golden/raster_triangle.h"
#include "golden/stencil_rasterizer.h"
#include "golden/tile_grid.h"

namespace hsvsim::golden {

// Selects the tiles of one set-up triangle that neither the zmin / zmax test nor, when
// `bounds` is given, the depth-bounds test rejects and that the triangle covers; counts
// the visits and the rejections. Returns the number of (triangle, tile) pairs visited.
std::uint64_t selectBruteForceTiles(const RasterTriangle& t, StencilMethod method,
                                    const TileGrid& grid, const TileDepthRange& tile_depth,
                                    const DepthBounds* bounds, TileSelection& selection,
                                    Counters& c);

// The bounds the tile level applies: DB's with the tile test, none with the pixel test
// (whose bounds reject pixels only, in rasterizeStencil).
constexpr const DepthBounds* tileLevelBounds(const DepthBounds* bounds, DepthBoundsTest test) {
  return test == DepthBoundsTest::Tile ? bounds : nullptr;
}

}  // namespace hsvsim::golden
