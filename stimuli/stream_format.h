#pragma once
// Byte-level helpers of the binary stream (.hsvb): little-endian words and float32 bit
// patterns, independent of the host's byte order.

#include <cstdint>
#include <cstring>

namespace hsvsim::stimuli {

inline constexpr char kBinaryMagic[4] = {'H', 'S', 'V', 'B'};

inline std::uint32_t loadU32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

inline float loadF32(const unsigned char* p) {
  const std::uint32_t bits = loadU32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

inline void storeU32(unsigned char* p, std::uint32_t v) {
  p[0] = static_cast<unsigned char>(v);
  p[1] = static_cast<unsigned char>(v >> 8);
  p[2] = static_cast<unsigned char>(v >> 16);
  p[3] = static_cast<unsigned char>(v >> 24);
}

inline void storeF32(unsigned char* p, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  storeU32(p, bits);
}

}  // namespace hsvsim::stimuli
