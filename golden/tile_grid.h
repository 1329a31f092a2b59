#pragma once
// The screen divided into square tiles of tile_size pixels; the last column and row of
// tiles may be partial.

#include <cstdint>

#include "golden/raster_triangle.h"

namespace hsvsim::golden {

class TileGrid {
 public:
  TileGrid(std::uint32_t width, std::uint32_t height, std::uint32_t tile_size)
      : width_(static_cast<std::int32_t>(width)),
        height_(static_cast<std::int32_t>(height)),
        tile_size_(static_cast<std::int32_t>(tile_size)),
        tiles_x_((width_ + tile_size_ - 1) / tile_size_),
        tiles_y_((height_ + tile_size_ - 1) / tile_size_) {}

  std::int32_t width() const { return width_; }
  std::int32_t height() const { return height_; }
  std::int32_t tileSize() const { return tile_size_; }
  std::int32_t tilesX() const { return tiles_x_; }
  std::int32_t tilesY() const { return tiles_y_; }
  std::int32_t tileCount() const { return tiles_x_ * tiles_y_; }
  std::int32_t tileIndex(std::int32_t tx, std::int32_t ty) const { return ty * tiles_x_ + tx; }

  // The pixels of tile (tx, ty), clipped to the screen.
  PixelRect tileRect(std::int32_t tx, std::int32_t ty) const {
    PixelRect r;
    r.x0 = tx * tile_size_;
    r.y0 = ty * tile_size_;
    r.x1 = r.x0 + tile_size_ < width_ ? r.x0 + tile_size_ : width_;
    r.y1 = r.y0 + tile_size_ < height_ ? r.y0 + tile_size_ : height_;
    return r;
  }

  // Tiles overlapped by a pixel rectangle, as a half-open tile-index rectangle.
  PixelRect tilesCovering(const PixelRect& pixels) const {
    if (pixels.empty()) return {};
    return {pixels.x0 / tile_size_, pixels.y0 / tile_size_, (pixels.x1 - 1) / tile_size_ + 1,
            (pixels.y1 - 1) / tile_size_ + 1};
  }

 private:
  std::int32_t width_, height_, tile_size_, tiles_x_, tiles_y_;
};

// The PSV buffers are cleared lazily, one block of pixels at a time, each with a clear bit
// on chip (paper, Section 5, which uses 32x32): golden counts the clears, the TLM model makes
// them. The block is a power of two and holds whole tiles (stage1.clear_block_pixels).
inline constexpr std::uint32_t kDefaultClearBlockPixels = 32;

// Tile sizes the model supports (the paper uses 8; the model adds 4, 16 and 32).
constexpr bool isSupportedTileSize(std::uint32_t n) {
  return n == 4 || n == 8 || n == 16 || n == 32;
}

// log2 of a supported tile size.
constexpr int tileSizeShift(std::int32_t tile_size) {
  int shift = 0;
  while ((1 << shift) < tile_size) ++shift;
  return shift;
}

}  // namespace hsvsim::golden
