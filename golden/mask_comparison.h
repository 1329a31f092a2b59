#pragma once
// Comparing two shadow masks pixel for pixel, naming the first difference the way a
// scoreboard reports it: pixel, tile, expected and actual.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsvsim::golden {

struct MaskDifference {
  std::uint64_t pixels = 0;  // how many pixels differ
  // The first differing pixel in row order (row 0 at the bottom) and its tile.
  std::int32_t px = 0, py = 0, tile_x = 0, tile_y = 0;
  std::uint8_t expected = 0, actual = 0;
};

// Nothing when the masks are equal. Both masks are width x height, row 0 at the bottom.
std::optional<MaskDifference> compareMasks(const std::vector<std::uint8_t>& expected,
                                           const std::vector<std::uint8_t>& actual,
                                           std::uint32_t width, std::uint32_t tile_size);

// "pixel (x, y) in tile (tx, ty): expected shadow, got lit (n pixels differ)".
std::string describe(const MaskDifference& d);

}  // namespace hsvsim::golden
