#include "golden/depth_buffer.h"

#include <algorithm>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "golden/pixel_coverage.h"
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

namespace {

// Min and max of the tile's stored depths. With SSE2, four columns at a time: minps(x, lo)
// is std::min(lo, x) lane by lane, and the minimum of a set does not depend on the order
// it is taken in (but for which of +0 and -0 comes out, which no comparison tells apart).
void tileMinMax(const DepthBuffer& depth, const PixelRect& r, float& lo, float& hi) {
  lo = hi = depth.at(r.x0, r.y0);
  std::int32_t vector_end = r.x0;
#if defined(__SSE2__)
  vector_end = r.x0 + (r.x1 - r.x0) / 4 * 4;
  if (vector_end > r.x0) {
    __m128 lo4 = _mm_set1_ps(lo), hi4 = lo4;
    for (std::int32_t py = r.y0; py < r.y1; ++py) {
      const float* row = depth.row(py);
      for (std::int32_t px = r.x0; px < vector_end; px += 4) {
        const __m128 v = _mm_loadu_ps(row + px);
        lo4 = _mm_min_ps(v, lo4);
        hi4 = _mm_max_ps(v, hi4);
      }
    }
    lo4 = _mm_min_ps(lo4, _mm_movehl_ps(lo4, lo4));
    hi4 = _mm_max_ps(hi4, _mm_movehl_ps(hi4, hi4));
    lo = _mm_cvtss_f32(_mm_min_ss(lo4, _mm_shuffle_ps(lo4, lo4, 1)));
    hi = _mm_cvtss_f32(_mm_max_ss(hi4, _mm_shuffle_ps(hi4, hi4, 1)));
  }
#endif
  for (std::int32_t py = r.y0; py < r.y1; ++py) {
    const float* row = depth.row(py);
    for (std::int32_t px = vector_end; px < r.x1; ++px) {
      lo = std::min(lo, row[px]);
      hi = std::max(hi, row[px]);
    }
  }
}

}  // namespace

TileDepthRange computeTileDepthRange(const DepthBuffer& depth, const TileGrid& grid) {
  TileDepthRange range;
  range.zmin.resize(grid.tileCount());
  range.zmax.resize(grid.tileCount());
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      const std::int32_t tile = grid.tileIndex(tx, ty);
      tileMinMax(depth, grid.tileRect(tx, ty), range.zmin[tile], range.zmax[tile]);
    }
  }
  return range;
}

}  // namespace hsvsim::golden
