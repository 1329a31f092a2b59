#include "golden/raster_triangle.h"

#include <algorithm>
#include <cmath>

namespace hsvsim::golden {
namespace {

std::int32_t floorDiv(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return static_cast<std::int32_t>(q);
}

std::int32_t snap(float window_coordinate) {
  // Relative to pixel centres; 0.5 and the scale by 256 are exact in float32.
  return static_cast<std::int32_t>(
      std::lrint((window_coordinate - 0.5f) * static_cast<float>(kSubpixelOne)));
}

}  // namespace

bool isInclusiveEdge(std::int64_t dx, std::int64_t dy) {
  // Left edges (going down) and bottom edges (horizontal, going right), y up.
  return dy < 0 || (dy == 0 && dx > 0);
}

WindowVertex toWindow(const glm::vec4& clip, std::uint32_t width, std::uint32_t height) {
  const float half_w = 0.5f * static_cast<float>(width);
  const float half_h = 0.5f * static_cast<float>(height);
  const float inv_w = 1.0f / clip.w;
  WindowVertex out;
  const float xw = (clip.x * inv_w) * half_w + half_w;
  const float yw = (clip.y * inv_w) * half_h + half_h;
  out.x = snap(xw);
  out.y = snap(yw);
  out.fx = xw - 0.5f;
  out.fy = yw - 0.5f;
  // Clipping leaves z / w within [-1, 1] up to rounding; keep depth in the depth range.
  out.z = std::clamp(0.5f * (clip.z * inv_w) + 0.5f, 0.0f, 1.0f);
  return out;
}

RasterTriangle setupTriangle(const std::array<WindowVertex, 3>& v, const std::array<bool, 3>& open,
                             std::uint32_t width, std::uint32_t height) {
  RasterTriangle t;
  const std::int64_t area2 = static_cast<std::int64_t>(v[1].x - v[0].x) * (v[2].y - v[0].y) -
                             static_cast<std::int64_t>(v[2].x - v[0].x) * (v[1].y - v[0].y);
  t.front_facing = area2 > 0;
  t.degenerate = area2 == 0;

  // Rasterize counter-clockwise: a clockwise triangle swaps vertices 1 and 2, which keeps
  // vertex 0 (the depth plane's reference) and maps edges (0,1,2) to (2,1,0).
  std::array<int, 3> order{0, 1, 2};
  std::array<bool, 3> edge_open = open;
  if (area2 < 0) {
    order = {0, 2, 1};
    edge_open = {open[2], open[1], open[0]};
  }
  std::array<double, 3> fx{}, fy{};
  for (int i = 0; i < 3; ++i) {
    t.x[i] = v[order[i]].x;
    t.y[i] = v[order[i]].y;
    t.z[i] = v[order[i]].z;
    fx[i] = v[order[i]].fx;
    fy[i] = v[order[i]].fy;
  }
  t.edge_open = edge_open;
  t.has_open_edge = edge_open[0] || edge_open[1] || edge_open[2];

  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const std::int64_t dx = static_cast<std::int64_t>(t.x[j]) - t.x[i];
    const std::int64_t dy = static_cast<std::int64_t>(t.y[j]) - t.y[i];
    // E(X, Y) = dx * (Y - y_i) - dy * (X - x_i): positive to the left of the edge.
    t.edge_a[i] = -dy;
    t.edge_b[i] = dx;
    t.edge_c[i] = dy * t.x[i] - dx * t.y[i] + (isInclusiveEdge(dx, dy) ? 1 : 0);
  }

  const auto [xmin, xmax] = std::minmax({t.x[0], t.x[1], t.x[2]});
  const auto [ymin, ymax] = std::minmax({t.y[0], t.y[1], t.y[2]});
  t.box_x0 = xmin;
  t.box_x1 = xmax;
  t.box_y0 = ymin;
  t.box_y1 = ymax;
  t.bounds.x0 =
      std::max<std::int32_t>(0, -floorDiv(-static_cast<std::int64_t>(xmin), kSubpixelOne));
  t.bounds.y0 =
      std::max<std::int32_t>(0, -floorDiv(-static_cast<std::int64_t>(ymin), kSubpixelOne));
  t.bounds.x1 =
      std::min<std::int32_t>(static_cast<std::int32_t>(width), floorDiv(xmax, kSubpixelOne) + 1);
  t.bounds.y1 =
      std::min<std::int32_t>(static_cast<std::int32_t>(height), floorDiv(ymax, kSubpixelOne) + 1);

  t.touch_bounds.x0 = std::max<std::int32_t>(0, floorDiv(xmin, kSubpixelOne));
  t.touch_bounds.y0 = std::max<std::int32_t>(0, floorDiv(ymin, kSubpixelOne));
  t.touch_bounds.x1 =
      std::min<std::int32_t>(static_cast<std::int32_t>(width),
                             -floorDiv(-static_cast<std::int64_t>(xmax), kSubpixelOne) + 1);
  t.touch_bounds.y1 =
      std::min<std::int32_t>(static_cast<std::int32_t>(height),
                             -floorDiv(-static_cast<std::int64_t>(ymax), kSubpixelOne) + 1);

  const auto [zlo, zhi] = std::minmax({t.z[0], t.z[1], t.z[2]});
  t.z_lo = zlo;
  t.z_hi = zhi;

  // Depth plane through the unsnapped vertices. Differences of float32 values and their
  // products are exact in double; only the final subtraction and division round.
  t.x_ref = fx[0];
  t.y_ref = fy[0];
  t.z_ref = t.z[0];
  if (!t.degenerate) {
    const double dx1 = fx[1] - fx[0], dy1 = fy[1] - fy[0];
    const double dx2 = fx[2] - fx[0], dy2 = fy[2] - fy[0];
    const double dz1 = static_cast<double>(t.z[1]) - t.z[0];
    const double dz2 = static_cast<double>(t.z[2]) - t.z[0];
    const double area = dx1 * dy2 - dx2 * dy1;
    // Snapping can leave a triangle with area whose float positions are collinear.
    if (area != 0.0) {
      t.dzdx = (dz1 * dy2 - dz2 * dy1) / area;
      t.dzdy = (dx1 * dz2 - dx2 * dz1) / area;
      t.has_plane = true;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double m = std::fabs(t.z_ref) + std::fabs(t.dzdx * (fx[i] - t.x_ref)) +
                     std::fabs(t.dzdy * (fy[i] - t.y_ref));
    t.plane_magnitude = std::max(t.plane_magnitude, m);
  }
  return t;
}

}  // namespace hsvsim::golden
