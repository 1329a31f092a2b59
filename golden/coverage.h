#pragma once
// Coverage of pixel centres by a set-up triangle, over a rectangle of pixels. Inline: it
// is the inner loop of every rasterizer in the model.

#include <cstdint>

#include "golden/raster_triangle.h"

namespace hsvsim::golden {

enum class RectCoverage : std::uint8_t { None, Partial, Full };

// Conservative-exact summary of the coverage of rect (non-empty) from the edge values at
// its corner pixel centres: None and Full are exact, Partial may still cover nothing.
inline RectCoverage rectCoverage(const RasterTriangle& t, const PixelRect& r) {
  if (t.degenerate) return RectCoverage::None;
  bool full = true;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t e00 = t.edgeAt(i, r.x0, r.y0);
    const std::int64_t e10 = t.edgeAt(i, r.x1 - 1, r.y0);
    const std::int64_t e01 = t.edgeAt(i, r.x0, r.y1 - 1);
    const std::int64_t e11 = t.edgeAt(i, r.x1 - 1, r.y1 - 1);
    if (e00 <= 0 && e10 <= 0 && e01 <= 0 && e11 <= 0) return RectCoverage::None;
    if (e00 <= 0 || e10 <= 0 || e01 <= 0 || e11 <= 0) full = false;
  }
  return full ? RectCoverage::Full : RectCoverage::Partial;
}

// Calls fn(px, py) for every pixel centre of rect covered by t, row by row.
template <typename Fn>
inline void forEachCoveredPixel(const RasterTriangle& t, const PixelRect& r, Fn&& fn) {
  const RectCoverage c = rectCoverage(t, r);
  if (c == RectCoverage::None) return;
  if (c == RectCoverage::Full) {
    for (std::int32_t py = r.y0; py < r.y1; ++py) {
      for (std::int32_t px = r.x0; px < r.x1; ++px) fn(px, py);
    }
    return;
  }
  const std::int64_t step0 = t.edge_a[0] * kSubpixelOne;
  const std::int64_t step1 = t.edge_a[1] * kSubpixelOne;
  const std::int64_t step2 = t.edge_a[2] * kSubpixelOne;
  for (std::int32_t py = r.y0; py < r.y1; ++py) {
    std::int64_t e0 = t.edgeAt(0, r.x0, py);
    std::int64_t e1 = t.edgeAt(1, r.x0, py);
    std::int64_t e2 = t.edgeAt(2, r.x0, py);
    for (std::int32_t px = r.x0; px < r.x1; ++px) {
      if ((e0 > 0) & (e1 > 0) & (e2 > 0)) fn(px, py);
      e0 += step0;
      e1 += step1;
      e2 += step2;
    }
  }
}

}  // namespace hsvsim::golden
