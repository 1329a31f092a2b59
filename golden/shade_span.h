#pragma once
// The lighting pass's shadow term of one row span, shared by the golden model and the
// hardware model's lighting unit.

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "golden/lane_count.h"
#include "golden/stencil_op.h"

namespace hsvsim::golden {
namespace detail {

// Shadow terms of pixels [x0, x1): in shadow where covered by geometry and the stencil is
// not clear. lanes(px) gives pixels px..px+3's stencil values as 32-bit lanes, at(px) one
// value. With SSE2, four pixels at a time (the same comparisons); the scalar loop does the
// tail.
template <typename Lanes, typename At>
inline std::uint64_t shadeSpanOf(const float* depth_row, std::uint8_t* mask_row, std::int32_t x0,
                                 std::int32_t x1, std::uint64_t& shadowed, Lanes&& lanes, At&& at) {
  std::uint64_t covered = 0, in_shadow = 0;
  std::int32_t px = x0;
#if defined(__SSE2__)
  static_assert(kStencilClear == 0, "the SIMD loop compares the stencil with zero");
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128i zero = _mm_setzero_si128(), low_bit = _mm_set1_epi32(1);
  for (; px + 4 <= x1; px += 4) {
    const __m128i geometry = _mm_castps_si128(_mm_cmplt_ps(_mm_loadu_ps(depth_row + px), one));
    const __m128i shadow = _mm_andnot_si128(_mm_cmpeq_epi32(lanes(px), zero), geometry);
    covered += laneCount(_mm_movemask_ps(_mm_castsi128_ps(geometry)));
    in_shadow += laneCount(_mm_movemask_ps(_mm_castsi128_ps(shadow)));
    const __m128i bits = _mm_and_si128(shadow, low_bit);
    const std::int32_t mask_bytes =
        _mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(bits, zero), zero));
    std::memcpy(mask_row + px, &mask_bytes, 4);
  }
#endif
  for (; px < x1; ++px) {
    const bool geometry = depth_row[px] < 1.0f;
    const bool shadow = geometry && at(px) != kStencilClear;
    mask_row[px] = shadow ? 1 : 0;
    covered += geometry ? 1 : 0;
    in_shadow += shadow ? 1 : 0;
  }
  shadowed += in_shadow;
  return covered;
}

}  // namespace detail

// Shadow terms of pixels [x0, x1) of one row. Returns the number of pixels covered by
// geometry and adds the shadowed ones.
inline std::uint64_t shadeSpan(const float* depth_row, const std::uint8_t* stencil_row,
                               std::uint8_t* mask_row, std::int32_t x0, std::int32_t x1,
                               std::uint64_t& shadowed) {
  return detail::shadeSpanOf(
      depth_row, mask_row, x0, x1, shadowed,
#if defined(__SSE2__)
      [&](std::int32_t px) {
        std::int32_t bytes;
        std::memcpy(&bytes, stencil_row + px, 4);
        const __m128i zero = _mm_setzero_si128();
        return _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(bytes), zero), zero);
      },
#else
      [](std::int32_t) { return 0; },
#endif
      [&](std::int32_t px) { return stencil_row[px]; });
}

// The same for a span whose stencil values all equal `stencil` (a uniform tile's Smin):
// the stencil is not read.
inline std::uint64_t shadeUniformSpan(const float* depth_row, std::uint8_t stencil,
                                      std::uint8_t* mask_row, std::int32_t x0, std::int32_t x1,
                                      std::uint64_t& shadowed) {
  return detail::shadeSpanOf(
      depth_row, mask_row, x0, x1, shadowed,
#if defined(__SSE2__)
      [v = _mm_set1_epi32(stencil)](std::int32_t) { return v; },
#else
      [](std::int32_t) { return 0; },
#endif
      [stencil](std::int32_t) { return stencil; });
}

}  // namespace hsvsim::golden
