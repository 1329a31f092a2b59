#include "golden/stencil_rasterizer.h"

#include "golden/coverage.h"
#include "golden/stencil_op.h"

namespace hsvsim::golden {
namespace {

struct RowCounts {
  std::uint64_t processed = 0, writes = 0, rejected = 0;
};

// Depth-tests and stencil-updates pixels [x0, x1) of one row, all covered. Branch-free
// so that the compiler can vectorize it: this is the model's innermost loop. Everything
// it reads is a local, since stores through the uint8_t row may alias anything.
template <bool kBounds>
inline void stencilSpan(const RasterTriangle::DepthRow z, std::int32_t x0, std::int32_t x1,
                        const float* depth_row, std::uint8_t* stencil_row, std::int8_t delta_pass,
                        std::int8_t delta_fail, const DepthBounds bounds, RowCounts& n) {
  std::uint64_t processed = 0, writes = 0;
  for (std::int32_t px = x0; px < x1; ++px) {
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
    std::int32_t x0 = rect.x0, x1 = rect.x1;
    if (coverage == RectCoverage::Partial) {
      // A triangle covers one contiguous span of each row: find its ends.
      std::int64_t e0 = t.edgeAt(0, rect.x0, py);
      std::int64_t e1 = t.edgeAt(1, rect.x0, py);
      std::int64_t e2 = t.edgeAt(2, rect.x0, py);
      auto inside = [&] { return e0 > 0 && e1 > 0 && e2 > 0; };
      auto step = [&] {
        e0 += step0;
        e1 += step1;
        e2 += step2;
      };
      while (x0 < rect.x1 && !inside()) ++x0, step();
      x1 = x0;
      while (x1 < rect.x1 && inside()) ++x1, step();
      if (x0 == x1) continue;
    }
    stencilSpan<kBounds>(t.depthRow(py), x0, x1, depth.row(py), stencil.row(py), delta_pass,
                         delta_fail, bounds, n);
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
