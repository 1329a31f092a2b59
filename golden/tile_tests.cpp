#include "golden/tile_tests.h"

#include "golden/coverage.h"

#include <algorithm>
#include <cmath>

namespace hsvsim::golden {
namespace {

// Rounding slack of the depth plane, in units of its magnitude: the plane coefficients
// carry about 2 ulp and each evaluation 4 ulp of the term sum (docs/golden.md derives the
// bound); 36 ulp leaves a wide margin.
constexpr double kPlaneSlack = 4.0e-15;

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

bool mayIntersectRect(const RasterTriangle& t, const PixelRect& r) {
  return testRect(t, r).may_intersect;
}

bool openEdgeMayCrossRect(const RasterTriangle& t, const PixelRect& r) {
  const FixedRect fr = centreRect(r);
  for (int i = 0; i < 3; ++i) {
    if (!t.edge_open[i])
      continue;
    const int j = (i + 1) % 3;
    const auto [xmin, xmax] = std::minmax(t.x[i], t.x[j]);
    const auto [ymin, ymax] = std::minmax(t.y[i], t.y[j]);
    if (!boxesOverlap(xmin, ymin, xmax, ymax, fr))
      continue;
    // The line through the edge, both orientations: the segment misses the rectangle
    // when all corners lie strictly on one side.
    const std::int64_t a = -(static_cast<std::int64_t>(t.y[j]) - t.y[i]);
    const std::int64_t b = static_cast<std::int64_t>(t.x[j]) - t.x[i];
    const std::int64_t c = -(a * t.x[i] + b * t.y[i]);
    if (allCornersNegative(a, b, c, fr) || allCornersNegative(-a, -b, -c, fr))
      continue;
    return true;
  }
  return false;
}

DepthRelation classifyDepth(const RasterTriangle& t, const PixelRect& r, float zmin, float zmax) {
  double lo = t.z_lo, hi = t.z_hi;
  if (t.has_plane) {
    // The plane is linear: its extremes over a rectangle are at the corners. The plane
    // goes through the unsnapped vertices, and an edge a triangle shares with another
    // runs up to half a sub-pixel step from its snapped image; the rectangle is widened
    // by a full step so that the point where two planes meet on a shared edge crossing
    // the tile lies inside it (docs/golden.md).
    constexpr double kWiden = 1.0 / kSubpixelOne;
    // The evaluation below rounds monotonically in each coordinate, so its extremes over
    // the corners are at the corners the gradient's signs pick.
    const double x_lo = r.x0 - kWiden - t.x_ref, x_hi = r.x1 - 1 + kWiden - t.x_ref;
    const double y_lo = r.y0 - kWiden - t.y_ref, y_hi = r.y1 - 1 + kWiden - t.y_ref;
    const bool up_x = t.dzdx >= 0, up_y = t.dzdy >= 0;
    const double pmin = (t.z_ref + t.dzdy * (up_y ? y_lo : y_hi)) + t.dzdx * (up_x ? x_lo : x_hi);
    const double pmax = (t.z_ref + t.dzdy * (up_y ? y_hi : y_lo)) + t.dzdx * (up_x ? x_hi : x_lo);
    const double magnitude =
        std::max(t.plane_magnitude,
                 std::fabs(t.z_ref) + std::max(std::fabs(t.dzdy * y_lo), std::fabs(t.dzdy * y_hi)) +
                     std::max(std::fabs(t.dzdx * x_lo), std::fabs(t.dzdx * x_hi)));
    const double slack = kPlaneSlack * magnitude;
    lo = std::clamp(pmin - slack, static_cast<double>(t.z_lo), static_cast<double>(t.z_hi));
    hi = std::clamp(pmax + slack, static_cast<double>(t.z_lo), static_cast<double>(t.z_hi));
  }
  // Rounding to float32 is monotone, so these bounds survive it.
  if (static_cast<float>(lo) >= zmax)
    return DepthRelation::Behind;
  if (static_cast<float>(hi) < zmin)
    return DepthRelation::InFront;
  return DepthRelation::Straddles;
}

}  // namespace hsvsim::golden
