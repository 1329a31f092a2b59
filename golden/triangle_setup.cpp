#include "golden/triangle_setup.h"

#include "golden/clipper.h"

namespace hsvsim::golden {

TriangleSetup::TriangleSetup(std::uint32_t width, std::uint32_t height)
    : width_(width),
      height_(height),
      guard_x_(guardBandNdc(width)),
      guard_y_(guardBandNdc(height)) {}

std::size_t TriangleSetup::append(const ClipTriangle& tri,
                                  const std::array<bool, 3>& input_edge_open,
                                  std::vector<RasterTriangle>& out) const {
  const ClippedPolygon poly = clipTriangle(tri, guard_x_, guard_y_);
  if (poly.count < 3) return 0;

  auto isOpen = [&](EdgeOrigin o) {
    switch (o) {
      case EdgeOrigin::Input0:
        return input_edge_open[0];
      case EdgeOrigin::Input1:
        return input_edge_open[1];
      case EdgeOrigin::Input2:
        return input_edge_open[2];
      case EdgeOrigin::ClipPlane:
        return true;
      case EdgeOrigin::FanDiagonal:
        return false;
    }
    return true;
  };

  std::array<WindowVertex, kMaxClippedVertices> win{};
  for (int i = 0; i < poly.count; ++i) win[i] = toWindow(poly.v[i], width_, height_);

  // Fan (v0, vk, vk+1): its first and last edges are diagonals except at the ends.
  for (int k = 1; k + 1 < poly.count; ++k) {
    const EdgeOrigin e0 = k == 1 ? poly.edge[0] : EdgeOrigin::FanDiagonal;
    const EdgeOrigin e1 = poly.edge[k];
    const EdgeOrigin e2 = k + 2 == poly.count ? poly.edge[poly.count - 1] : EdgeOrigin::FanDiagonal;
    out.push_back(setupTriangle({win[0], win[k], win[k + 1]}, {isOpen(e0), isOpen(e1), isOpen(e2)},
                                width_, height_));
  }
  return static_cast<std::size_t>(poly.count - 2);
}

}  // namespace hsvsim::golden
