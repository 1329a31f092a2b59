#pragma once
// On-chip per-tile state of the hierarchical algorithm (paper Sections 4.1, 4.3.2):
// Smin / Smax over the tile's stencil values and the full-shadow (FS) bit.

#include <cstdint>
#include <vector>

namespace hsvsim::golden {

struct HierarchicalStencil {
  explicit HierarchicalStencil(std::int32_t tiles)
      : smin(tiles, 0), smax(tiles, 0), full_shadow(tiles, 0) {}
  bool uniform(std::int32_t tile) const { return smin[tile] == smax[tile]; }

  std::vector<std::uint8_t> smin, smax, full_shadow;
};

}  // namespace hsvsim::golden
