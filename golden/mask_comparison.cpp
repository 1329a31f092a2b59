#include "golden/mask_comparison.h"

namespace hsvsim::golden {

std::optional<MaskDifference> compareMasks(const std::vector<std::uint8_t>& expected,
                                           const std::vector<std::uint8_t>& actual,
                                           std::uint32_t width, std::uint32_t tile_size) {
  std::optional<MaskDifference> d;
  const std::size_t n = std::min(expected.size(), actual.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (expected[i] == actual[i]) continue;
    if (!d) {
      d = MaskDifference{};
      d->px = static_cast<std::int32_t>(i % width);
      d->py = static_cast<std::int32_t>(i / width);
      d->tile_x = d->px / static_cast<std::int32_t>(tile_size);
      d->tile_y = d->py / static_cast<std::int32_t>(tile_size);
      d->expected = expected[i];
      d->actual = actual[i];
    }
    ++d->pixels;
  }
  // A size mismatch is a difference of every pixel one side lacks.
  if (expected.size() != actual.size()) {
    if (!d) d = MaskDifference{};
    d->pixels += expected.size() > n ? expected.size() - n : actual.size() - n;
  }
  return d;
}

std::string describe(const MaskDifference& d) {
  auto term = [](std::uint8_t v) { return v ? "shadow" : "lit"; };
  return "pixel (" + std::to_string(d.px) + ", " + std::to_string(d.py) + ") in tile (" +
         std::to_string(d.tile_x) + ", " + std::to_string(d.tile_y) + "): expected " +
         term(d.expected) + ", got " + term(d.actual) + " (" + std::to_string(d.pixels) +
         " pixels differ)";
}

}  // namespace hsvsim::golden
