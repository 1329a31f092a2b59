#include "modules/depth_snapshot.h"

#include <vector>

namespace hsvsim::hw {

void readDepthBuffer(MemoryPort& port, const FrameLayout& layout, golden::DepthBuffer& out,
                     std::vector<float>& tiled) {
  const golden::TileGrid& grid = layout.grid();
  tiled.resize(std::size_t{layout.tilePixels()} * grid.tileCount());
  port.peek(layout.depthRegion(), tiled.data(),
            static_cast<std::uint32_t>(tiled.size() * sizeof(float)));
  for (std::int32_t tile = 0; tile < grid.tileCount(); ++tile) {
    const float* values = &tiled[std::size_t{layout.tilePixels()} * tile];
    forEachTilePixel(grid, tile, [&](std::int32_t px, std::int32_t py, std::int32_t offset) {
      out.at(px, py) = values[offset];
    });
  }
}

}  // namespace hsvsim::hw
