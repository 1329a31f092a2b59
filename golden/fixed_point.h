#pragma once
// Sub-pixel fixed point of window coordinates (docs/golden.md): 8 fractional bits. Coordinates
// are stored relative to pixel centres: pixel (px, py) has its centre at
// (px << kSubpixelBits, py << kSubpixelBits).

#include <cstdint>

namespace hsvsim::golden {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int32_t kSubpixelOne = 1 << kSubpixelBits;

// Fixed-point coordinate of a pixel centre.
constexpr std::int64_t pixelCentre(std::int32_t pixel) {
  return static_cast<std::int64_t>(pixel) * kSubpixelOne;
}

}  // namespace hsvsim::golden
