#pragma once
// Triangle setup: viewport transform, sub-pixel snapping, integer edge functions with the
// tie-break rule, facing, and the window-space depth plane. Everything a rasterizer, a
// tile classifier or a hardware unit needs to know about one triangle.

#include <array>
#include <cstdint>

#include <glm/vec4.hpp>

#include "golden/fixed_point.h"

namespace hsvsim::golden {

// Half-open pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

struct RasterTriangle {
  // Snapped vertices, counter-clockwise in window space (y up).
  std::array<std::int32_t, 3> x{}, y{};
  // Window-space depth of each vertex (float32, as OpenGL computes it).
  std::array<float, 3> z{};
  bool front_facing = true;
  // Zero area after snapping: covers no pixel, but still bounds the volume's surface.
  bool degenerate = false;
  // Edge i runs from vertex i to vertex i+1. A pixel centre (X, Y) is covered when
  // edge_a[i] * X + edge_b[i] * Y + edge_c[i] > 0 for all three edges; the tie-break
  // rule is folded into edge_c.
  std::array<std::int64_t, 3> edge_a{}, edge_b{}, edge_c{};
  // Edges that do not close against another triangle of the same volume (clip-plane
  // edges and open mesh edges), by the index above.
  std::array<bool, 3> edge_open{};
  bool has_open_edge = false;
  // Depth plane z(px, py) = z_ref + dzdy * (py - y_ref) + dzdx * (px - x_ref) in pixel
  // units relative to pixel centres, through the unsnapped vertex positions, clamped to
  // [z_lo, z_hi], rounded to float32.
  double x_ref = 0, y_ref = 0, z_ref = 0, dzdx = 0, dzdy = 0;
  double z_lo = 0, z_hi = 0;
  // Largest |term| sum of the plane evaluation at the vertices: scales rounding slack.
  double plane_magnitude = 0;
  // False when the unsnapped positions are collinear (no plane through them): depth is
  // then z_ref, and tile tests bound it by the vertex range alone.
  bool has_plane = false;
  // Bounding box of the snapped vertices, in sub-pixel units.
  std::int64_t box_x0 = 0, box_y0 = 0, box_x1 = 0, box_y1 = 0;
  // Pixels whose centres may be covered, clipped to the viewport.
  PixelRect bounds;
  // Pixels whose centres lie in or next to the triangle's bounding box, clipped to the
  // viewport: every tile whose pixel-centre rectangle the triangle can touch has one. A
  // degenerate triangle between two pixel rows has an empty `bounds` but not this.
  PixelRect touch_bounds;

  // The depth plane along one pixel row, as values a rasterizer keeps in registers.
  struct DepthRow {
    double row, dzdx, x_ref, z_lo, z_hi;
    float at(std::int32_t px) const {
      double zd = row + dzdx * (static_cast<double>(px) - x_ref);
      zd = zd < z_lo ? z_lo : (zd > z_hi ? z_hi : zd);
      return static_cast<float>(zd);
    }
  };
  DepthRow depthRow(std::int32_t py) const {
    return {z_ref + dzdy * (static_cast<double>(py) - y_ref), dzdx, x_ref, z_lo, z_hi};
  }
  // Depth of the triangle at a pixel centre: the single definition every rasterizer uses.
  float depthAt(std::int32_t px, std::int32_t py) const { return depthRow(py).at(px); }

  std::int64_t edgeAt(int i, std::int32_t px, std::int32_t py) const {
    return edge_a[i] * pixelCentre(px) + edge_b[i] * pixelCentre(py) + edge_c[i];
  }

  // Evaluates all three edges (no short circuit): cheaper than a mispredicted branch.
  bool covers(std::int32_t px, std::int32_t py) const {
    return !degenerate & (edgeAt(0, px, py) > 0) & (edgeAt(1, px, py) > 0) &
           (edgeAt(2, px, py) > 0);
  }
  // Coverage of any point (X, Y) in sub-pixel units, by the same rule as pixel centres.
  bool coversPoint(std::int64_t px, std::int64_t py) const {
    for (int i = 0; i < 3; ++i) {
      if (edge_a[i] * px + edge_b[i] * py + edge_c[i] <= 0) return false;
    }
    return !degenerate;
  }
};

// The tie-break rule: whether a pixel centre exactly on the directed edge (dx, dy) of a
// counter-clockwise triangle belongs to the triangle. See docs/golden.md.
bool isInclusiveEdge(std::int64_t dx, std::int64_t dy);

// Window-space vertex after the perspective division and the viewport transform.
struct WindowVertex {
  std::int32_t x = 0, y = 0;  // snapped, relative to pixel centres
  float z = 0.0f;
  // Unsnapped position relative to pixel centres: the depth plane goes through these,
  // as in Mesa's llvmpipe, so that depth does not move with the sub-pixel snapping.
  float fx = 0.0f, fy = 0.0f;
};

WindowVertex toWindow(const glm::vec4& clip, std::uint32_t width, std::uint32_t height);

// Sets up a triangle from three window vertices given in submission order; open[i] says
// whether edge i (vertex i to i+1) is open.
RasterTriangle setupTriangle(const std::array<WindowVertex, 3>& v, const std::array<bool, 3>& open,
                             std::uint32_t width, std::uint32_t height);

}  // namespace hsvsim::golden
