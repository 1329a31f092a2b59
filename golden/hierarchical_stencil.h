#pragma once
// On-chip per-tile state of the hierarchical algorithm (paper Sections 4.1, 4.3.2):
// Smin / Smax over the tile's stencil values and the full-shadow (FS) bit.

#include <cstdint>
#include <vector>

#include "golden/stencil_op.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hsvsim::golden {

struct HierarchicalStencil {
  explicit HierarchicalStencil(std::int32_t tiles)
      : smin(tiles, 0), smax(tiles, 0), full_shadow(tiles, 0) {}
  bool uniform(std::int32_t tile) const { return smin[tile] == smax[tile]; }
  // Whether the shadow test (stencil != clear) has one answer over the whole tile, so that
  // the lighting pass need not read its per-pixel stencil (Section 4.1: the per-pixel values
  // are not accessed where [Smin, Smax] decides the test): the tile is uniform, or every
  // value is on one side of clear, which is wholly in shadow.
  bool shadowDecided(std::int32_t tile) const {
    return uniform(tile) || smin[tile] > kStencilClear || smax[tile] < kStencilClear;
  }

  std::vector<std::uint8_t> smin, smax, full_shadow;
};

// Smin / Smax of a tile, gathered a row at a time. With SSE2, eight or sixteen values at a
// time in vector registers, reduced once in lo() and hi().
class StencilRange {
 public:
  void add(const std::uint8_t* values, std::int32_t count) {
    std::int32_t i = 0;
#if defined(__SSE2__)
    for (; i + 16 <= count; i += 16) {
      widen(_mm_loadu_si128(reinterpret_cast<const __m128i*>(values + i)));
    }
    for (; i + 8 <= count; i += 8) {
      const __m128i half = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(values + i));
      widen(_mm_unpacklo_epi64(half, half));
    }
#endif
    for (; i < count; ++i) {
      lo_ = values[i] < lo_ ? values[i] : lo_;
      hi_ = values[i] > hi_ ? values[i] : hi_;
    }
  }
  // Of every value added; 255 and 0 when none was.
  std::uint8_t lo() const {
#if defined(__SSE2__)
    const std::uint8_t v = reduce(lo4_, [](__m128i a, __m128i b) { return _mm_min_epu8(a, b); });
    return v < lo_ ? v : lo_;
#else
    return lo_;
#endif
  }
  std::uint8_t hi() const {
#if defined(__SSE2__)
    const std::uint8_t v = reduce(hi4_, [](__m128i a, __m128i b) { return _mm_max_epu8(a, b); });
    return v > hi_ ? v : hi_;
#else
    return hi_;
#endif
  }

 private:
#if defined(__SSE2__)
  void widen(__m128i v) {
    lo4_ = _mm_min_epu8(lo4_, v);
    hi4_ = _mm_max_epu8(hi4_, v);
  }
  template <typename Op>
  static std::uint8_t reduce(__m128i v, Op op) {
    v = op(v, _mm_srli_si128(v, 8));
    v = op(v, _mm_srli_si128(v, 4));
    v = op(v, _mm_srli_si128(v, 2));
    v = op(v, _mm_srli_si128(v, 1));
    return static_cast<std::uint8_t>(_mm_cvtsi128_si32(v) & 0xFF);
  }
  __m128i lo4_ = _mm_set1_epi8(static_cast<char>(0xFF)), hi4_ = _mm_setzero_si128();
#endif
  std::uint8_t lo_ = 255, hi_ = 0;
};

}  // namespace hsvsim::golden
