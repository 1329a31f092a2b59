#include "golden/brute_force_tiles.h"

#include "golden/tile_classifier.h"
#include "golden/tile_traversal.h"

namespace hsvsim::golden {

std::uint64_t selectBruteForceTiles(const RasterTriangle& t, StencilMethod method,
                                    const TileGrid& grid, const TileDepthRange& tile_depth,
                                    const DepthBounds* bounds, TileSelection& selection,
                                    Counters& c) {
  std::uint64_t visited = 0, bounds_rejected = 0, zculled = 0;
  selection.clear();
  forEachTouchedTile(grid, t, [&](const TouchedTile& touched) {
    const std::int32_t tile = touched.index;
    ++visited;
    const float zmin = tile_depth.zmin[tile], zmax = tile_depth.zmax[tile];
    if (bounds && outsideDepthBounds(*bounds, zmin, zmax)) {
      ++bounds_rejected;
      return;
    }
    const DepthRelation relation = touched.classify(zmin, zmax);
    if (zCulled(method, relation)) {
      ++zculled;
      return;
    }
    if (touched.coverage != RectCoverage::None) {
      selection.select(tile % grid.tilesX(), tile / grid.tilesX(),
                       relation == countedRelation(method));
    }
  });
  c.triangle_tiles_visited += visited;
  c.triangle_tiles_bounds_rejected += bounds_rejected;
  c.triangle_tiles_zcull += zculled;
  return visited;
}

}  // namespace hsvsim::golden
