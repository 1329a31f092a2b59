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

// Widens [lo, hi] to take in `count` stencil values: Smin / Smax of a tile, a row at a time.
inline void widenStencilRange(const std::uint8_t* values, std::int32_t count, std::uint8_t& lo,
                              std::uint8_t& hi) {
  std::uint8_t l = lo, h = hi;
  for (std::int32_t i = 0; i < count; ++i) {
    l = values[i] < l ? values[i] : l;
    h = values[i] > h ? values[i] : h;
  }
  lo = l;
  hi = h;
}

}  // namespace hsvsim::golden
