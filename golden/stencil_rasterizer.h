#pragma once
// Per-pixel stencil rasterization of one shadow-volume triangle inside one tile: the
// work BF and DB do everywhere and H does only in boundary tiles.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "golden/counters.h"
#include "golden/depth_buffer.h"
#include "golden/frame.h"
#include "golden/raster_triangle.h"

namespace hsvsim::golden {

struct StencilBuffer {
  StencilBuffer(std::uint32_t w, std::uint32_t h)
      : width(w), height(h), value(std::size_t{w} * h, 0) {}
  std::uint8_t& at(std::int32_t px, std::int32_t py) {
    return value[static_cast<std::size_t>(py) * width + static_cast<std::size_t>(px)];
  }
  std::uint8_t at(std::int32_t px, std::int32_t py) const {
    return value[static_cast<std::size_t>(py) * width + static_cast<std::size_t>(px)];
  }
  std::uint8_t* row(std::int32_t py) { return &value[static_cast<std::size_t>(py) * width]; }
  const std::uint8_t* row(std::int32_t py) const {
    return &value[static_cast<std::size_t>(py) * width];
  }
  std::uint32_t width, height;
  std::vector<std::uint8_t> value;  // row 0 at the bottom
};

// The tiles of one triangle that the tile-level tests sent to per-pixel rasterization.
// Sized for the whole grid once; clear() costs only what the last triangle selected.
class TileSelection {
 public:
  TileSelection(std::int32_t tiles_x, std::int32_t tiles_y, std::int32_t tile_size)
      : tiles_x_(tiles_x),
        tile_size_(tile_size),
        bits_(static_cast<std::size_t>(tiles_x) * tiles_y, 0),
        row_first_(tiles_y, tiles_x),
        row_last_(tiles_y, -1) {}

  // depth_decided: the tile's zmin / zmax alone decide the depth test of every pixel the
  // triangle covers there (the hardware need not read the tile's depth for it).
  void select(std::int32_t tx, std::int32_t ty, bool depth_decided = false) {
    std::uint8_t& b = bits_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
    const std::uint8_t mark = depth_decided ? kDepthDecided : kNeedsDepth;
    if (b) {
      b = std::min(b, mark);
      return;
    }
    b = mark;
    selected_.push_back(ty * tiles_x_ + tx);
    if (row_last_[ty] < 0) rows_.push_back(ty);
    row_first_[ty] = std::min(row_first_[ty], tx);
    row_last_[ty] = std::max(row_last_[ty], tx);
  }
  void clear() {
    for (std::int32_t tile : selected_) bits_[tile] = 0;
    for (std::int32_t ty : rows_) {
      row_first_[ty] = tiles_x_;
      row_last_[ty] = -1;
    }
    selected_.clear();
    rows_.clear();
  }
  bool selected(std::int32_t tx, std::int32_t ty) const {
    return bits_[static_cast<std::size_t>(ty) * tiles_x_ + tx] != 0;
  }
  bool depthDecided(std::int32_t tx, std::int32_t ty) const {
    return bits_[static_cast<std::size_t>(ty) * tiles_x_ + tx] == kDepthDecided;
  }
  bool empty() const { return selected_.empty(); }
  std::int32_t tileSize() const { return tile_size_; }
  // Tile rows with a selected tile, and the first and last selected column of each.
  const std::vector<std::int32_t>& rows() const { return rows_; }
  std::int32_t firstInRow(std::int32_t ty) const { return row_first_[ty]; }
  std::int32_t lastInRow(std::int32_t ty) const { return row_last_[ty]; }

 private:
  static constexpr std::uint8_t kNeedsDepth = 1, kDepthDecided = 2;
  std::int32_t tiles_x_, tile_size_;
  std::vector<std::uint8_t> bits_;
  std::vector<std::int32_t> row_first_, row_last_, selected_, rows_;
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
