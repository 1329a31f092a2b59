#include "golden/stencil_rasterizer.h"

#include "golden/coverage.h"
#include "golden/stencil_op.h"

namespace hsvsim::golden {
namespace {

struct RowCounts {
  std::uint64_t processed = 0, writes = 0, rejected = 0;
};

// Depth-tests and stencil-updates pixels [x0, x1) of row py for which covered(px) holds.
// Written as a plain loop over row pointers: this is the model's innermost loop.
template <bool kBounds, typename Covered>
inline void stencilRow(const RasterTriangle::DepthRow z, std::int32_t x0, std::int32_t x1,
                       const float* depth_row, std::uint8_t* stencil_row, std::int8_t delta_pass,
                       std::int8_t delta_fail, const DepthBounds bounds, Covered&& covered,
                       RowCounts& n) {
  // Everything the loop reads is a local: stores through the uint8_t row may alias
  // anything, which would otherwise reload the triangle from memory at every pixel.
  RowCounts local = n;
  for (std::int32_t px = x0; px < x1; ++px) {
    if (!covered(px)) continue;
    const float stored = depth_row[px];
    if constexpr (kBounds) {
      if (!(stored >= bounds.zmin && stored <= bounds.zmax)) {
        ++local.rejected;
        continue;
      }
    }
    ++local.processed;
    const std::int8_t d = z.at(px) < stored ? delta_pass : delta_fail;
    local.writes += d != 0 ? 1 : 0;
    stencil_row[px] = static_cast<std::uint8_t>(stencil_row[px] + d);
  }
  n = local;
}

template <bool kBounds>
void rasterize(const RasterTriangle& t, const PixelRect& rect, RectCoverage coverage,
               StencilMethod method, const DepthBuffer& depth, const DepthBounds bounds,
               StencilBuffer& stencil, RowCounts& n) {
  if (coverage == RectCoverage::None) return;
  const std::int8_t delta_pass = stencilDelta(method, t.front_facing, true);
  const std::int8_t delta_fail = stencilDelta(method, t.front_facing, false);
  const std::int64_t step0 = t.edge_a[0] * kSubpixelOne;
  const std::int64_t step1 = t.edge_a[1] * kSubpixelOne;
  const std::int64_t step2 = t.edge_a[2] * kSubpixelOne;
  for (std::int32_t py = rect.y0; py < rect.y1; ++py) {
    const float* depth_row = depth.row(py);
    std::uint8_t* stencil_row = stencil.row(py);
    if (coverage == RectCoverage::Full) {
      stencilRow<kBounds>(t.depthRow(py), rect.x0, rect.x1, depth_row, stencil_row, delta_pass,
                          delta_fail, bounds, [](std::int32_t) { return true; }, n);
      continue;
    }
    // Edge values at x0 of this row; covered(px) is only ever asked in increasing px.
    std::int64_t e0 = t.edgeAt(0, rect.x0, py) - step0;
    std::int64_t e1 = t.edgeAt(1, rect.x0, py) - step1;
    std::int64_t e2 = t.edgeAt(2, rect.x0, py) - step2;
    stencilRow<kBounds>(t.depthRow(py), rect.x0, rect.x1, depth_row, stencil_row, delta_pass,
                        delta_fail, bounds,
                        [&](std::int32_t) {
                          e0 += step0;
                          e1 += step1;
                          e2 += step2;
                          return (e0 > 0) & (e1 > 0) & (e2 > 0);
                        },
                        n);
  }
}

}  // namespace

void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, RectCoverage coverage,
                      StencilMethod method, const DepthBuffer& depth, const DepthBounds* bounds,
                      StencilBuffer& stencil, Counters& counters) {
  RowCounts n;
  if (bounds) {
    rasterize<true>(t, rect, coverage, method, depth, *bounds, stencil, n);
  } else {
    rasterize<false>(t, rect, coverage, method, depth, DepthBounds{}, stencil, n);
  }
  // The depth-bounds test reads the stored depth of every covered pixel it examines.
  counters.shadow_z_reads += n.processed + n.rejected;
  counters.shadow_pixels_processed += n.processed;
  counters.shadow_stencil_reads += n.processed;
  counters.shadow_stencil_writes += n.writes;
  counters.shadow_pixels_bounds_rejected += n.rejected;
}

void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters) {
  rasterizeStencil(t, rect, rectCoverage(t, rect), method, depth, bounds, stencil, counters);
}

}  // namespace hsvsim::golden
