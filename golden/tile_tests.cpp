#include "golden/tile_tests.h"

#include "golden/pixel_coverage.h"

#include <algorithm>
#include <cmath>

namespace hsvsim::golden {
namespace {

struct FixedRect {
  std::int64_t x0, y0, x1, y1;  // closed, in sub-pixel units
};

FixedRect centreRect(const PixelRect& r) {
  return {pixelCentre(r.x0), pixelCentre(r.y0), pixelCentre(r.x1 - 1), pixelCentre(r.y1 - 1)};
}

bool boxesOverlap(std::int64_t ax0, std::int64_t ay0, std::int64_t ax1, std::int64_t ay1,
                  const FixedRect& b) {
  return ax0 <= b.x1 && ax1 >= b.x0 && ay0 <= b.y1 && ay1 >= b.y0;
}

// Whether every corner of the rectangle lies strictly on the negative side of the line
// a*X + b*Y + c = 0.
bool allCornersNegative(std::int64_t a, std::int64_t b, std::int64_t c, const FixedRect& r) {
  return a * r.x0 + b * r.y0 + c < 0 && a * r.x1 + b * r.y0 + c < 0 &&
         a * r.x0 + b * r.y1 + c < 0 && a * r.x1 + b * r.y1 + c < 0;
}

}  // namespace

bool openEdgeMayCrossRect(const RasterTriangle& t, const PixelRect& r) {
  const FixedRect fr = centreRect(r);
  for (int i = 0; i < 3; ++i) {
    if (!t.edge_open[i]) continue;
    const int j = (i + 1) % 3;
    const auto [xmin, xmax] = std::minmax(t.x[i], t.x[j]);
    const auto [ymin, ymax] = std::minmax(t.y[i], t.y[j]);
    if (!boxesOverlap(xmin, ymin, xmax, ymax, fr)) continue;
    // The line through the edge, both orientations: the segment misses the rectangle
    // when all corners lie strictly on one side.
    const std::int64_t a = -(static_cast<std::int64_t>(t.y[j]) - t.y[i]);
    const std::int64_t b = static_cast<std::int64_t>(t.x[j]) - t.x[i];
    const std::int64_t c = -(a * t.x[i] + b * t.y[i]);
    if (allCornersNegative(a, b, c, fr) || allCornersNegative(-a, -b, -c, fr)) continue;
    return true;
  }
  return false;
}

}  // namespace hsvsim::golden
