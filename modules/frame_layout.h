#pragma once
// Where the units keep a frame's buffers in memory (docs/memory-map.md): depth and stencil
// tile by tile, each tile's pixels row by row; the PSV buffers entry by entry in clear-block
// clear blocks, so that clearing a block is one write; the delay-stream ring. A PSV entry is
// 2 bytes: a stencil and a flag byte. Per tile, or with the 2x2 shared sample point
// (golden/shared_sample.h) per group of four tiles, whose flag byte holds each tile's
// boundary and `first` bits.

#include <cstdint>
#include <vector>

#include "golden/tile_grid.h"
#include "tlm/memory_map.h"

namespace hsvsim::modules {

inline constexpr std::uint32_t kPsvEntryBytes = 2;  // stencil byte, flag byte

// Bytes of one tile's depth in memory traffic: tile_pixels x 4 bytes less the share that
// lossless Z compression saves (the paper assumes 50%).
std::uint32_t compressedDepthTileBytes(std::uint32_t tile_pixels, double compression);

// Calls fn(x0, py, offset, count) for every on-screen row of a tile: pixels x0 .. x0 + count - 1
// of row py, offset being the first one's index in the tile's memory layout (rows of
// tile_size pixels, bottom row first).
template <typename Fn>
void forEachTileRow(const golden::TileGrid& grid, std::int32_t tile, Fn&& fn) {
  const std::int32_t ts = grid.tileSize();
  const golden::PixelRect r = grid.tileRect(tile % grid.tilesX(), tile / grid.tilesX());
  for (std::int32_t py = r.y0; py < r.y1; ++py) fn(r.x0, py, (py - r.y0) * ts, r.x1 - r.x0);
}

// Calls fn(px, py, offset) for every on-screen pixel of a tile, offset as above.
template <typename Fn>
void forEachTilePixel(const golden::TileGrid& grid, std::int32_t tile, Fn&& fn) {
  forEachTileRow(grid, tile,
                 [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
                   for (std::int32_t i = 0; i < count; ++i) fn(x0 + i, py, offset + i);
                 });
}

class FrameLayout {
 public:
  // shared_sample: one PSV entry per 2x2 group of tiles (within one clear block).
  // clear_block_pixels: a power of two, at least the tile size.
  FrameLayout(const golden::TileGrid& grid, std::uint32_t psv_buffers,
              std::uint64_t delay_stream_bytes, bool shared_sample = false,
              std::uint32_t clear_block_pixels = golden::kDefaultClearBlockPixels);

  const golden::TileGrid& grid() const { return grid_; }
  // The address map with every region served by router output 0.
  const mem::MemoryMap& map() const { return map_; }

  std::uint32_t tilePixels() const { return tile_pixels_; }
  std::uint64_t depthTile(std::int32_t tile) const { return z_base_ + tile * tile_pixels_ * 4ull; }
  std::uint64_t stencilTile(std::int32_t tile) const {
    return stencil_base_ + std::uint64_t{tile_pixels_} * static_cast<std::uint64_t>(tile);
  }
  std::uint64_t depthRegion() const { return z_base_; }
  std::uint64_t stencilRegion() const { return stencil_base_; }
  std::uint64_t stencilBytes() const { return std::uint64_t{tile_pixels_} * grid_.tileCount(); }

  std::int32_t clearBlockOf(std::int32_t tile) const { return block_of_tile_[tile]; }
  std::int32_t clearBlocks() const { return blocks_x_ * blocks_y_; }
  bool sharedSample() const { return shared_sample_; }
  // 0 bottom left, 1 bottom right, 2 top left, 3 top right in its 2x2 group; 0 without.
  std::uint8_t groupPosition(std::int32_t tile) const { return position_[tile]; }
  // A tile's bits in its entry's flag byte.
  std::uint8_t boundaryBit(std::int32_t tile) const {
    return static_cast<std::uint8_t>(1u << (2 * position_[tile]));
  }
  std::uint8_t firstBit(std::int32_t tile) const {
    return static_cast<std::uint8_t>(2u << (2 * position_[tile]));
  }
  // The flag byte of a cleared entry: every tile's `first` bit set.
  std::uint8_t clearedFlags() const { return shared_sample_ ? 0xaa : 0x02; }
  std::uint64_t psvBuffer(std::uint32_t buffer) const {
    return psv_base_ + psv_buffer_bytes_ * buffer;
  }
  std::uint64_t psvEntry(std::uint32_t buffer, std::int32_t tile) const {
    return psvBuffer(buffer) + entry_offset_[tile];
  }
  // The tile's entry within any PSV buffer, in bytes: the order of the PSV layout.
  std::uint32_t psvEntryOffset(std::int32_t tile) const { return entry_offset_[tile]; }
  std::uint64_t psvBlock(std::uint32_t buffer, std::int32_t block) const {
    return psvBuffer(buffer) + std::uint64_t{entries_per_block_} * kPsvEntryBytes * block;
  }
  std::uint32_t psvBlockBytes() const { return entries_per_block_ * kPsvEntryBytes; }

  std::uint64_t ringBase() const { return ring_base_; }
  std::uint64_t ringBytes() const { return ring_bytes_; }

 private:
  golden::TileGrid grid_;
  mem::MemoryMap map_;
  std::uint32_t tile_pixels_;
  std::int32_t blocks_x_, blocks_y_;
  bool shared_sample_;
  std::uint32_t entries_per_block_ = 0;
  std::uint64_t z_base_, stencil_base_, psv_base_, psv_buffer_bytes_, ring_base_, ring_bytes_;
  std::vector<std::int32_t> block_of_tile_;  // by tile
  std::vector<std::uint32_t> entry_offset_;  // by tile, within a PSV buffer
  std::vector<std::uint8_t> position_;       // by tile: 0..3 in its group, 0 without groups
};

}  // namespace hsvsim::modules
