#pragma once
// Coverage of pixel centres by a set-up triangle, over a rectangle of pixels. Inline: it
// is the inner loop of every rasterizer in the model.

#include <cstdint>

#include "golden/raster_triangle.h"
#include "golden/row_spans.h"

namespace hsvsim::golden {

enum class RectCoverage : std::uint8_t { None, Partial, Full };

// One look at a triangle against a rectangle of pixel centres (non-empty), from the edge
// values at its four corners: whether the closed triangle may intersect the closed
// rectangle (false only when provably disjoint; degenerate triangles by their bounding
// box), and how much of it the triangle covers (None and Full exact, Partial may still
// cover nothing).
struct RectTest {
  bool may_intersect = false;
  RectCoverage coverage = RectCoverage::None;
};

// The test for the rectangles of one row of pixels [y0, y1]: the part of each edge
// function the row's rectangles share is computed once, and so is the row's half of the
// bounding-box test (missesRow). It keeps what it needs of the triangle, so that a
// traversal's stores cannot make it reload.
class RectRowTest {
 public:
  RectRowTest(const RasterTriangle& t, std::int32_t y0, std::int32_t y1)
      : box_x0_(t.box_x0), box_x1_(t.box_x1), degenerate_(t.degenerate) {
    const std::int64_t fy0 = pixelCentre(y0), fy1 = pixelCentre(y1);
    misses_row_ = t.box_y0 > fy1 || t.box_y1 < fy0;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t b = t.edge_b[i], c = t.edge_c[i];
      a_[i] = t.edge_a[i];
      row_max_[i] = b * (b > 0 ? fy1 : fy0) + c;
      row_min_[i] = b * (b > 0 ? fy0 : fy1) + c;
    }
  }

  // Whether the triangle's bounding box misses the row: then every test() is disjoint.
  bool missesRow() const { return misses_row_; }

  // The test for pixel columns [x0, x1] of a row the bounding box does not miss. Free of
  // branches but one: which tiles a thin triangle touches is not predictable.
  RectTest test(std::int32_t x0, std::int32_t x1) const {
    const std::int64_t fx0 = pixelCentre(x0), fx1 = pixelCentre(x1);
    bool inside = true, none = false, full = true;
    for (int i = 0; i < 3; ++i) {
      // A linear function's extremes over the rectangle are at the corners its
      // coefficients' signs pick.
      const std::int64_t a = a_[i];
      const std::int64_t e_max = a * (a > 0 ? fx1 : fx0) + row_max_[i];
      const std::int64_t e_min = a * (a > 0 ? fx0 : fx1) + row_min_[i];
      // The tie-break bias is in edge_c: a corner strictly outside the closed triangle
      // has a biased value below 0 whatever the edge.
      inside &= e_max >= 0;
      none |= e_max <= 0;
      full &= e_min > 0;
    }
    const bool box = (box_x0_ <= fx1) & (box_x1_ >= fx0);
    RectTest out;
    // A degenerate triangle is tested by its bounding box alone and covers nothing.
    out.may_intersect = box & (inside | degenerate_);
    out.coverage = (!out.may_intersect | none | degenerate_)
                       ? RectCoverage::None
                       : (full ? RectCoverage::Full : RectCoverage::Partial);
    return out;
  }

 private:
  std::int64_t box_x0_, box_x1_;
  bool degenerate_, misses_row_;
  std::int64_t a_[3], row_max_[3], row_min_[3];
};

// Calls fn(px, py) for every pixel centre of rect covered by t, row by row.
template <typename Fn>
inline void forEachCoveredPixel(const RasterTriangle& t, const PixelRect& r, Fn&& fn) {
  forEachRowSpan(t, r, [&](std::int32_t py, std::int32_t x0, std::int32_t x1) {
    for (std::int32_t px = x0; px < x1; ++px) fn(px, py);
  });
}

}  // namespace hsvsim::golden
