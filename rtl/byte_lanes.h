#pragma once
// Bytes on a wide RTL port (docs/rtl.md, "Delay-stream controller"): byte i of a buffer is
// bits 8i+7..8i of the port's sc_bv, as the blocks' byte order says (little-endian lanes).

#include <cstddef>
#include <cstdint>

#include <systemc>

namespace hsvsim::rtl {

// The first `n` bytes of `bytes` into the low lanes of a W-bit vector; the rest are zero.
template <int W>
sc_dt::sc_bv<W> toLanes(const std::uint8_t* bytes, std::size_t n) {
  sc_dt::sc_bv<W> v;
  for (int w = 0; w < W / 32; ++w) {
    std::uint32_t word = 0;
    for (int b = 0; b < 4; ++b) {
      const std::size_t i = 4 * static_cast<std::size_t>(w) + static_cast<std::size_t>(b);
      if (i < n) word |= std::uint32_t{bytes[i]} << (8 * b);
    }
    v.set_word(w, word);
  }
  return v;
}

// The low `n` bytes of a W-bit vector into `bytes`.
template <int W>
void fromLanes(const sc_dt::sc_bv<W>& v, std::uint8_t* bytes, std::size_t n) {
  for (std::size_t i = 0; i < n && i < W / 8; ++i) {
    bytes[i] = static_cast<std::uint8_t>(v.get_word(static_cast<int>(i / 4)) >> (8 * (i % 4)));
  }
}

}  // namespace hsvsim::rtl
