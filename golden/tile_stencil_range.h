#pragma once
// Smin / Smax of one tile, from the stencil buffer: what the hierarchical stencil holds
// for a tile after per-pixel work (paper Section 4.1). Shared by the golden model and the
// hardware's Stage 2.

#include "golden/hierarchical_stencil.h"
#include "golden/stencil_rasterizer.h"
#include "golden/tile_grid.h"

namespace hsvsim::golden {

inline StencilRange tileStencilRange(const StencilBuffer& stencil, const PixelRect& r) {
  StencilRange range;
  for (std::int32_t py = r.y0; py < r.y1; ++py) range.add(stencil.row(py) + r.x0, r.x1 - r.x0);
  return range;
}

}  // namespace hsvsim::golden
