#include "golden/depth_buffer.h"

#include <algorithm>

#include "golden/coverage.h"
#include "golden/triangle_setup.h"

namespace hsvsim::golden {

DepthBuffer renderDepthPrepass(const Frame& frame, DepthPrepassCounters* counters) {
  DepthBuffer depth(frame.width, frame.height);
  const TriangleSetup setup(frame.width, frame.height);
  DepthPrepassCounters local;
  std::vector<RasterTriangle> pieces;
  for (const ClipTriangle& tri : frame.occluders) {
    ++local.triangles;
    pieces.clear();
    setup.append(tri, {false, false, false}, pieces);
    for (const RasterTriangle& t : pieces) {
      forEachCoveredPixel(t, t.bounds, [&](std::int32_t px, std::int32_t py) {
        ++local.pixels_tested;
        const float z = t.depthAt(px, py);
        float& stored = depth.at(px, py);
        if (z < stored) {
          stored = z;
          ++local.pixels_written;
        }
      });
    }
  }
  if (counters) *counters = local;
  return depth;
}

TileDepthRange computeTileDepthRange(const DepthBuffer& depth, const TileGrid& grid) {
  TileDepthRange range;
  range.zmin.assign(grid.tileCount(), 1.0f);
  range.zmax.assign(grid.tileCount(), 0.0f);
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      const PixelRect r = grid.tileRect(tx, ty);
      float lo = depth.at(r.x0, r.y0), hi = lo;
      for (std::int32_t py = r.y0; py < r.y1; ++py) {
        for (std::int32_t px = r.x0; px < r.x1; ++px) {
          lo = std::min(lo, depth.at(px, py));
          hi = std::max(hi, depth.at(px, py));
        }
      }
      range.zmin[grid.tileIndex(tx, ty)] = lo;
      range.zmax[grid.tileIndex(tx, ty)] = hi;
    }
  }
  return range;
}

}  // namespace hsvsim::golden
