#pragma once
// From a clip-space triangle to the window-space triangles the rasterizers consume:
// clipping, fan triangulation, viewport transform and setup.

#include <array>
#include <cstdint>
#include <vector>

#include "golden/frame.h"
#include "golden/raster_triangle.h"

namespace hsvsim::golden {

class TriangleSetup {
 public:
  TriangleSetup(std::uint32_t width, std::uint32_t height);

  // Appends the set-up pieces of tri to out. input_edge_open[k] marks edge k of the input
  // (vertex k to k+1) as open; edges made by clipping are always open, fan diagonals
  // never. Returns the number of pieces appended.
  std::size_t append(const ClipTriangle& tri, const std::array<bool, 3>& input_edge_open,
                     std::vector<RasterTriangle>& out) const;

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }

 private:
  std::uint32_t width_, height_;
  float guard_x_, guard_y_;
};

}  // namespace hsvsim::golden
