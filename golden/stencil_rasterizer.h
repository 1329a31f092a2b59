#pragma once
// Per-pixel stencil rasterization of one shadow-volume triangle inside one tile: the
// work BF and DB do everywhere and H does only in boundary tiles.

#include <cstdint>
#include <vector>

#include "golden/counters.h"
#include "golden/coverage.h"
#include "golden/depth_buffer.h"
#include "golden/frame.h"
#include "golden/raster_triangle.h"

namespace hsvsim::golden {

struct StencilBuffer {
  StencilBuffer(std::uint32_t w, std::uint32_t h) : width(w), height(h), value(std::size_t{w} * h, 0) {}
  std::uint8_t& at(std::int32_t px, std::int32_t py) {
    return value[static_cast<std::size_t>(py) * width + static_cast<std::size_t>(px)];
  }
  std::uint8_t at(std::int32_t px, std::int32_t py) const {
    return value[static_cast<std::size_t>(py) * width + static_cast<std::size_t>(px)];
  }
  std::uint8_t* row(std::int32_t py) { return &value[static_cast<std::size_t>(py) * width]; }
  std::uint32_t width, height;
  std::vector<std::uint8_t> value;  // row 0 at the bottom
};

// Depth-tests and stencil-updates every pixel of rect covered by t. With bounds, a pixel
// whose stored depth lies outside them is rejected before the stencil is touched.
void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters);
// The same with the triangle's coverage of rect already known (tile traversal).
void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, RectCoverage coverage,
                      StencilMethod method, const DepthBuffer& depth, const DepthBounds* bounds,
                      StencilBuffer& stencil, Counters& counters);

}  // namespace hsvsim::golden
