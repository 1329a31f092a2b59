#pragma once
// The lighting pass's shadow term of one row span, shared by the golden model and the
// hardware model's lighting unit.

#include <cstdint>

#include "golden/stencil_op.h"

namespace hsvsim::golden {

// Shadow terms of pixels [x0, x1) of one row: in shadow where covered by geometry and the
// stencil is not clear. Returns the number of covered pixels and adds the shadowed ones.
inline std::uint64_t shadeSpan(const float* depth_row, const std::uint8_t* stencil_row,
                               std::uint8_t* mask_row, std::int32_t x0, std::int32_t x1,
                               std::uint64_t& shadowed) {
  std::uint64_t covered = 0, in_shadow = 0;
  for (std::int32_t px = x0; px < x1; ++px) {
    const bool geometry = depth_row[px] < 1.0f;
    const bool shadow = geometry && stencil_row[px] != kStencilClear;
    mask_row[px] = shadow ? 1 : 0;
    covered += geometry ? 1 : 0;
    in_shadow += shadow ? 1 : 0;
  }
  shadowed += in_shadow;
  return covered;
}

}  // namespace hsvsim::golden
