#pragma once
// Two-sided stencil operations of the shadow pass (8-bit, wrapping), docs/golden.md.

#include <cstdint>

#include "golden/frame.h"

namespace hsvsim::golden {

// Amount added to the stencil value (mod 256) by a fragment: Z-fail counts fragments that
// fail LESS (+1 back, -1 front), Z-pass fragments that pass it (+1 front, -1 back).
constexpr std::int8_t stencilDelta(StencilMethod m, bool front_facing, bool depth_pass) {
  if (m == StencilMethod::ZFail) {
    return depth_pass ? 0 : (front_facing ? -1 : 1);
  }
  return depth_pass ? (front_facing ? 1 : -1) : 0;
}

// Whether a triangle whose fragments all fail (behind) or all pass (in front) the depth
// test of a tile changes the stencil there: the triangles Stage 1 counts at the sample.
constexpr bool countsWhenBehind(StencilMethod m) {
  return m == StencilMethod::ZFail;
}

constexpr std::uint8_t kStencilClear = 0;

}  // namespace hsvsim::golden
