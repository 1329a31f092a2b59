#pragma once
// Conservative tests of a triangle against the 3D box of a tile: the tile's pixel-centre
// rectangle times [zmin, zmax]. These are the "early occlusion test" of the paper
// (Section 5.1) and the heart of Stage 1: any answer other than Straddles must hold for
// every pixel the per-pixel rasterizer could touch, under floating-point rounding.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "golden/raster_triangle.h"

namespace hsvsim::golden {

enum class DepthRelation : std::uint8_t {
  Behind,     // depthAt(p) >= zmax at every pixel of the rect the triangle covers
  InFront,    // depthAt(p) <  zmin at every pixel of the rect the triangle covers
  Straddles,  // neither could be proven
};

// Whether one of the triangle's open edges may cross the closed rectangle of r.
bool openEdgeMayCrossRect(const RasterTriangle& t, const PixelRect& r);

// classifyDepth in two steps, so that a tile traversal computes the part shared by a row
// of tiles once: the plane's bounds over pixel rows [y0, y1], then over columns [x0, x1].
// The row carries the plane's x-part too, so that a row of tiles needs nothing else of the
// triangle.
struct DepthRowBound {
  double zmin_part = 0, zmax_part = 0, magnitude_part = 0;
  double dzdx = 0, x_ref = 0, z_lo = 0, z_hi = 0, plane_magnitude = 0;
  bool has_plane = false;
};

namespace detail {
// Rounding slack of the depth plane, in units of its magnitude: the plane coefficients
// carry about 2 ulp and each evaluation 4 ulp of the term sum (docs/golden.md derives the
// bound); 36 ulp leaves a wide margin.
inline constexpr double kPlaneSlack = 4.0e-15;
// The plane goes through the unsnapped vertices, and an edge a triangle shares with another
// runs up to half a sub-pixel step from its snapped image: the rectangle is widened by a
// full step so that the point where two planes meet on a shared edge crossing the tile lies
// inside it (docs/golden.md).
inline constexpr double kWiden = 1.0 / kSubpixelOne;
}  // namespace detail

inline DepthRowBound depthRowBound(const RasterTriangle& t, std::int32_t y0, std::int32_t y1) {
  DepthRowBound b;
  b.z_lo = t.z_lo;
  b.z_hi = t.z_hi;
  if (!t.has_plane) return b;
  b.has_plane = true;
  b.dzdx = t.dzdx;
  b.x_ref = t.x_ref;
  b.plane_magnitude = t.plane_magnitude;
  const double y_lo = y0 - detail::kWiden - t.y_ref, y_hi = y1 + detail::kWiden - t.y_ref;
  const bool up_y = t.dzdy >= 0;
  b.zmin_part = t.z_ref + t.dzdy * (up_y ? y_lo : y_hi);
  b.zmax_part = t.z_ref + t.dzdy * (up_y ? y_hi : y_lo);
  b.magnitude_part =
      std::fabs(t.z_ref) + std::max(std::fabs(t.dzdy * y_lo), std::fabs(t.dzdy * y_hi));
  return b;
}

inline DepthRelation classifyDepth(const DepthRowBound& row, std::int32_t x0, std::int32_t x1,
                                   float zmin, float zmax) {
  double lo = row.z_lo, hi = row.z_hi;
  if (row.has_plane) {
    // The plane is linear and its evaluation rounds monotonically in each coordinate, so
    // the extremes over the rectangle are at the corners the gradient's signs pick.
    const double x_lo = x0 - detail::kWiden - row.x_ref, x_hi = x1 + detail::kWiden - row.x_ref;
    const bool up_x = row.dzdx >= 0;
    const double pmin = row.zmin_part + row.dzdx * (up_x ? x_lo : x_hi);
    const double pmax = row.zmax_part + row.dzdx * (up_x ? x_hi : x_lo);
    const double magnitude = std::max(
        row.plane_magnitude,
        row.magnitude_part + std::max(std::fabs(row.dzdx * x_lo), std::fabs(row.dzdx * x_hi)));
    const double slack = detail::kPlaneSlack * magnitude;
    lo = std::clamp(pmin - slack, row.z_lo, row.z_hi);
    hi = std::clamp(pmax + slack, row.z_lo, row.z_hi);
  }
  // Rounding to float32 is monotone, so these bounds survive it.
  if (static_cast<float>(lo) >= zmax) return DepthRelation::Behind;
  if (static_cast<float>(hi) < zmin) return DepthRelation::InFront;
  return DepthRelation::Straddles;
}

inline DepthRelation classifyDepth(const RasterTriangle& t, const PixelRect& r, float zmin,
                                   float zmax) {
  return classifyDepth(depthRowBound(t, r.y0, r.y1 - 1), r.x0, r.x1 - 1, zmin, zmax);
}

}  // namespace hsvsim::golden
