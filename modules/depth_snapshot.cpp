#include "modules/depth_snapshot.h"

#include <cstring>
#include <vector>

namespace hsvsim::modules {

void readDepthBuffer(MemoryPort& port, const FrameLayout& layout, golden::DepthBuffer& out,
                     std::vector<float>& scratch) {
  // A row of tiles at a time: the tiles of a row are contiguous in memory.
  const golden::TileGrid& grid = layout.grid();
  const std::size_t tile_pixels = layout.tilePixels();
  scratch.resize(tile_pixels * static_cast<std::size_t>(grid.tilesX()));
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    const std::int32_t first = ty * grid.tilesX();
    port.peek(layout.depthTile(first), scratch.data(),
              static_cast<std::uint32_t>(scratch.size() * sizeof(float)));
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      const float* values = &scratch[tile_pixels * static_cast<std::size_t>(tx)];
      forEachTileRow(
          grid, first + tx,
          [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
            std::memcpy(out.row(py) + x0, values + offset,
                        sizeof(float) * static_cast<std::size_t>(count));
          });
    }
  }
}

}  // namespace hsvsim::modules
