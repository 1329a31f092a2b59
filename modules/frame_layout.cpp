#include "modules/frame_layout.h"

#include <cmath>

namespace hsvsim::modules {
namespace {

std::uint32_t roundUp(std::int32_t value, std::int32_t multiple) {
  return static_cast<std::uint32_t>((value + multiple - 1) / multiple * multiple);
}

}  // namespace

std::uint32_t compressedDepthTileBytes(std::uint32_t tile_pixels, double compression) {
  return static_cast<std::uint32_t>(std::ceil(tile_pixels * 4.0 * (1.0 - compression)));
}

FrameLayout::FrameLayout(const golden::TileGrid& grid, std::uint32_t psv_buffers,
                         std::uint64_t delay_stream_bytes, bool shared_sample,
                         std::uint32_t clear_block_pixels)
    : grid_(grid),
      tile_pixels_(static_cast<std::uint32_t>(grid.tileSize() * grid.tileSize())),
      blocks_x_((grid.width() + static_cast<std::int32_t>(clear_block_pixels) - 1) /
                static_cast<std::int32_t>(clear_block_pixels)),
      blocks_y_((grid.height() + static_cast<std::int32_t>(clear_block_pixels) - 1) /
                static_cast<std::int32_t>(clear_block_pixels)),
      shared_sample_(shared_sample) {
  // Every buffer is sized for the screen rounded up to whole clear blocks, which hold whole
  // tiles.
  const auto block_pixels = static_cast<std::int32_t>(clear_block_pixels);
  mem::FrameMemoryLayout layout;
  layout.width = roundUp(grid.width(), block_pixels);
  layout.height = roundUp(grid.height(), block_pixels);
  layout.tile_size = static_cast<std::uint32_t>(grid.tileSize());
  layout.psv_buffers = psv_buffers;
  layout.psv_entry_bytes = kPsvEntryBytes;
  layout.delay_stream_bytes = delay_stream_bytes;
  map_ = mem::defaultMemoryMap(layout);
  z_base_ = map_.find("z")->base;
  stencil_base_ = map_.find("stencil")->base;
  psv_base_ = map_.find("psv")->base;
  psv_buffer_bytes_ = map_.find("psv")->size / psv_buffers;
  ring_base_ = map_.find("delay_stream")->base;
  ring_bytes_ = delay_stream_bytes;
  // Entries per clear block side: one per tile, or one per 2x2 group of tiles.
  const std::int32_t tiles_per_block_side = block_pixels / grid.tileSize();
  const std::int32_t tiles_per_entry_side = shared_sample ? 2 : 1;
  const std::int32_t entries_per_block_side = tiles_per_block_side / tiles_per_entry_side;
  entries_per_block_ = static_cast<std::uint32_t>(entries_per_block_side * entries_per_block_side);
  block_of_tile_.resize(grid.tileCount());
  entry_offset_.resize(grid.tileCount());
  position_.resize(grid.tileCount());
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      const std::int32_t tile = grid.tileIndex(tx, ty);
      const std::int32_t block = ty / tiles_per_block_side * blocks_x_ + tx / tiles_per_block_side;
      const std::int32_t ex = tx % tiles_per_block_side / tiles_per_entry_side;
      const std::int32_t ey = ty % tiles_per_block_side / tiles_per_entry_side;
      block_of_tile_[tile] = block;
      entry_offset_[tile] = (static_cast<std::uint32_t>(block) * entries_per_block_ +
                             static_cast<std::uint32_t>(ey * entries_per_block_side + ex)) *
                            kPsvEntryBytes;
      position_[tile] = shared_sample ? static_cast<std::uint8_t>(ty % 2 * 2 + tx % 2) : 0;
    }
  }
}

}  // namespace hsvsim::modules
