#pragma once
// Per-pixel stencil rasterization of one shadow-volume triangle inside one tile: the
// work BF and DB do everywhere and H does only in boundary tiles.

#include <cstdint>
#include <vector>

#include "golden/counters.h"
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

// A set of tiles within a rectangle of tile indices: the tiles of one triangle that the
// tile-level tests sent to per-pixel rasterization.
struct TileSelection {
  void reset(const PixelRect& tile_rect, std::int32_t size) {
    tiles = tile_rect;
    tile_size = size;
    stride = tile_rect.x1 - tile_rect.x0;
    bits.assign(tile_rect.empty() ? 0 : static_cast<std::size_t>(stride) * (tile_rect.y1 - tile_rect.y0), 0);
    count = 0;
  }
  void select(std::int32_t tx, std::int32_t ty) {
    std::uint8_t& b = bits[static_cast<std::size_t>(ty - tiles.y0) * stride + (tx - tiles.x0)];
    count += b ? 0 : 1;
    b = 1;
  }
  bool selected(std::int32_t tx, std::int32_t ty) const {
    return bits[static_cast<std::size_t>(ty - tiles.y0) * stride + (tx - tiles.x0)] != 0;
  }
  bool empty() const { return count == 0; }

  PixelRect tiles;
  std::int32_t tile_size = 8, stride = 0;
  std::vector<std::uint8_t> bits;
  std::size_t count = 0;
};

// Depth-tests and stencil-updates every pixel of rect covered by t. With bounds, a pixel
// whose stored depth lies outside them is rejected before the stencil is touched.
void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters);
// The same over the selected tiles only, in one scanline pass over the triangle.
void rasterizeStencil(const RasterTriangle& t, const TileSelection& tiles, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters);

}  // namespace hsvsim::golden
