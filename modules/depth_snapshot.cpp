#include "modules/depth_snapshot.h"

#include <cstring>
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
    forEachTileRow(grid, tile,
                   [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
                     std::memcpy(out.row(py) + x0, values + offset,
                                 sizeof(float) * static_cast<std::size_t>(count));
                   });
  }
}

}  // namespace hsvsim::hw
