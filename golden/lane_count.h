#pragma once
// Set bits of a four-lane SIMD comparison mask (_mm_movemask_ps): the baseline x86-64
// target has no popcnt instruction.

#include <cstdint>

namespace hsvsim::golden {

inline std::uint32_t laneCount(int mask4) {
  static constexpr std::uint8_t kBits[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
  return kBits[mask4 & 0xF];
}

}  // namespace hsvsim::golden
