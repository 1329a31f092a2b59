#include "golden/stencil_rasterizer.h"

#include <algorithm>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "golden/lane_count.h"
#include "golden/row_spans.h"
#include "golden/stencil_op.h"
#include "golden/tile_grid.h"

namespace hsvsim::golden {
namespace {

struct RowCounts {
  std::uint64_t processed = 0, writes = 0, rejected = 0;
};

// Depth-tests and stencil-updates pixels [x0, x1) of one row of row_width pixels, all
// covered: the model's innermost loop. Everything it reads is a local, since stores
// through the uint8_t row may alias anything. With SSE2, four pixels at a time: the same
// IEEE operations in the same order as RasterTriangle::DepthRow::at (clamping as max then
// min is the same for z_lo <= z_hi), so the results are bit-identical to the scalar loop.
// The last group of a span is masked rather than finished pixel by pixel (thin triangles
// make short spans, and a loop of one to three pixels mispredicts): its lanes past x1 read
// the row and write back the stencil bytes they read. Only a group that would run past
// the row's end is left to the scalar loop.
template <bool kBounds>
inline void stencilSpan(const RasterTriangle::DepthRow z, std::int32_t x0, std::int32_t x1,
                        [[maybe_unused]] std::int32_t row_width, const float* depth_row,
                        std::uint8_t* stencil_row, std::int8_t delta_pass, std::int8_t delta_fail,
                        const DepthBounds bounds, RowCounts& n) {
  std::uint64_t processed = 0, writes = 0;
  std::int32_t px = x0;
#if defined(__SSE2__)
  const __m128d row = _mm_set1_pd(z.row), dzdx = _mm_set1_pd(z.dzdx);
  const __m128d x_ref = _mm_set1_pd(z.x_ref), lo = _mm_set1_pd(z.z_lo), hi = _mm_set1_pd(z.z_hi);
  const __m128i d_pass = _mm_set1_epi32(delta_pass), d_fail = _mm_set1_epi32(delta_fail);
  const __m128 b_min = _mm_set1_ps(bounds.zmin), b_max = _mm_set1_ps(bounds.zmax);
  const __m128i zero = _mm_setzero_si128(), end = _mm_set1_epi32(x1);
  for (; px < x1 && px + 4 <= row_width; px += 4) {
    const __m128i xs = _mm_add_epi32(_mm_set1_epi32(px), _mm_setr_epi32(0, 1, 2, 3));
    const __m128i active = _mm_cmplt_epi32(xs, end);
    const __m128d x01 = _mm_cvtepi32_pd(xs);
    const __m128d x23 = _mm_cvtepi32_pd(_mm_srli_si128(xs, 8));
    auto depth = [&](__m128d x) {
      const __m128d zd = _mm_add_pd(row, _mm_mul_pd(dzdx, _mm_sub_pd(x, x_ref)));
      return _mm_cvtpd_ps(_mm_min_pd(_mm_max_pd(zd, lo), hi));
    };
    const __m128 zf = _mm_movelh_ps(depth(x01), depth(x23));
    const __m128 stored = _mm_loadu_ps(depth_row + px);
    const __m128i pass = _mm_castps_si128(_mm_cmplt_ps(zf, stored));
    __m128i d = _mm_or_si128(_mm_and_si128(pass, d_pass), _mm_andnot_si128(pass, d_fail));
    __m128i counted = active;
    if constexpr (kBounds) {
      const __m128i inside =
          _mm_castps_si128(_mm_and_ps(_mm_cmpge_ps(stored, b_min), _mm_cmple_ps(stored, b_max)));
      counted = _mm_and_si128(counted, inside);
    }
    d = _mm_and_si128(d, counted);
    processed += laneCount(_mm_movemask_ps(_mm_castsi128_ps(counted)));
    const int nonzero = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(d, zero))) ^ 0xF;
    writes += laneCount(nonzero);
    std::int32_t old_bytes;
    std::memcpy(&old_bytes, stencil_row + px, 4);
    const __m128i bytes = _mm_packs_epi16(_mm_packs_epi32(d, zero), zero);
    const std::int32_t updated =
        _mm_cvtsi128_si32(_mm_add_epi8(_mm_cvtsi32_si128(old_bytes), bytes));
    std::memcpy(stencil_row + px, &updated, 4);
  }
#endif
  for (; px < x1; ++px) {
    const float stored = depth_row[px];
    const bool inside = !kBounds || (stored >= bounds.zmin && stored <= bounds.zmax);
    const std::int8_t d = inside ? (z.at(px) < stored ? delta_pass : delta_fail) : 0;
    processed += inside ? 1 : 0;
    writes += d != 0 ? 1 : 0;
    stencil_row[px] = static_cast<std::uint8_t>(stencil_row[px] + d);
  }
  n.processed += processed;
  n.writes += writes;
  n.rejected += static_cast<std::uint64_t>(x1 - x0) - processed;
}

// Every covered span `spans` yields as (py, x0, x1), depth-tested and stencil-updated; the
// bounds test is compiled in or out.
template <bool kBounds, typename Spans>
void rasterizeSpans(const RasterTriangle& t, Spans&& spans, StencilMethod method,
                    const DepthBuffer& depth, const DepthBounds bounds, StencilBuffer& stencil,
                    RowCounts& n) {
  const std::int8_t delta_pass = stencilDelta(method, t.front_facing, true);
  const std::int8_t delta_fail = stencilDelta(method, t.front_facing, false);
  const auto row_width = static_cast<std::int32_t>(depth.width());
  spans([&](std::int32_t py, std::int32_t x0, std::int32_t x1) {
    stencilSpan<kBounds>(t.depthRow(py), x0, x1, row_width, depth.row(py), stencil.row(py),
                         delta_pass, delta_fail, bounds, n);
  });
}

template <typename Spans>
void rasterize(const RasterTriangle& t, Spans&& spans, StencilMethod method,
               const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
               Counters& counters) {
  RowCounts n;
  if (bounds) {
    rasterizeSpans<true>(t, spans, method, depth, *bounds, stencil, n);
  } else {
    rasterizeSpans<false>(t, spans, method, depth, DepthBounds{}, stencil, n);
  }
  // The depth-bounds test reads the stored depth of every covered pixel it examines.
  counters.shadow_z_reads += n.processed + n.rejected;
  counters.shadow_pixels_processed += n.processed;
  counters.shadow_stencil_reads += n.processed;
  counters.shadow_stencil_writes += n.writes;
  counters.shadow_pixels_bounds_rejected += n.rejected;
}

}  // namespace

void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters) {
  rasterize(
      t, [&](auto&& span) { forEachRowSpan(t, rect, span); }, method, depth, bounds, stencil,
      counters);
}

void rasterizeStencil(const RasterTriangle& t, const TileSelection& tiles, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters) {
  if (tiles.empty()) return;
  const std::int32_t ts = tiles.tileSize(), ts_shift = tileSizeShift(ts);
  // One scanline pass per tile row that has selected tiles, over the columns between its
  // first and last selected tile; spans are split at tile boundaries and only selected
  // tiles are rasterized.
  const auto spans = [&](auto&& span) {
    for (std::int32_t ty : tiles.rows()) {
      const PixelRect band{std::max(t.bounds.x0, tiles.firstInRow(ty) * ts),
                           std::max(t.bounds.y0, ty * ts),
                           std::min(t.bounds.x1, (tiles.lastInRow(ty) + 1) * ts),
                           std::min(t.bounds.y1, (ty + 1) * ts)};
      forEachRowSpan(t, band, [&](std::int32_t py, std::int32_t x0, std::int32_t x1) {
        for (std::int32_t a = x0; a < x1;) {
          const std::int32_t tx = a >> ts_shift;  // a >= 0
          const std::int32_t b = std::min(x1, (tx + 1) * ts);
          if (tiles.selected(tx, ty)) span(py, a, b);
          a = b;
        }
      });
    }
  };
  rasterize(t, spans, method, depth, bounds, stencil, counters);
}

}  // namespace hsvsim::golden
