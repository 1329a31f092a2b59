#pragma once
// Where DB applies a volume's depth bounds (stage2.depth_bounds_test, docs/golden.md).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace hsvsim::golden {

enum class DepthBoundsTest : std::uint8_t {
  // A tile whose depth range lies outside the bounds is skipped whole; the pixels of the
  // tiles left are tested one by one.
  Tile,
  // Every pixel the zmin / zmax test leaves is rasterized and its stored depth read; the
  // bounds reject pixels only (EXT_depth_bounds_test as the paper's DB row implies: its Z
  // traffic equals BF's).
  Pixel,
};

inline constexpr std::array<std::string_view, 2> kDepthBoundsTestNames = {"tile", "pixel"};

constexpr std::string_view depthBoundsTestName(DepthBoundsTest t) {
  return kDepthBoundsTestNames[static_cast<std::size_t>(t)];
}

constexpr std::optional<DepthBoundsTest> parseDepthBoundsTest(std::string_view name) {
  if (name == kDepthBoundsTestNames[0]) return DepthBoundsTest::Tile;
  if (name == kDepthBoundsTestNames[1]) return DepthBoundsTest::Pixel;
  return std::nullopt;
}

}  // namespace hsvsim::golden
