#include "golden/stencil_rasterizer.h"

#include "golden/coverage.h"
#include "golden/stencil_op.h"

namespace hsvsim::golden {

void rasterizeStencil(const RasterTriangle& t, const PixelRect& rect, StencilMethod method,
                      const DepthBuffer& depth, const DepthBounds* bounds, StencilBuffer& stencil,
                      Counters& counters) {
  const std::int8_t delta_pass = stencilDelta(method, t.front_facing, true);
  const std::int8_t delta_fail = stencilDelta(method, t.front_facing, false);
  std::uint64_t processed = 0, writes = 0, rejected = 0;
  forEachCoveredPixel(t, rect, [&](std::int32_t px, std::int32_t py) {
    const float stored = depth.at(px, py);
    if (bounds && !(stored >= bounds->zmin && stored <= bounds->zmax)) {
      ++rejected;
      return;
    }
    ++processed;
    const std::int8_t d = t.depthAt(px, py) < stored ? delta_pass : delta_fail;
    if (d != 0) {
      std::uint8_t& s = stencil.at(px, py);
      s = static_cast<std::uint8_t>(s + d);
      ++writes;
    }
  });
  // The depth-bounds test reads the stored depth of every covered pixel it examines.
  counters.shadow_z_reads += processed + rejected;
  counters.shadow_pixels_processed += processed;
  counters.shadow_stencil_reads += processed;
  counters.shadow_stencil_writes += writes;
  counters.shadow_pixels_bounds_rejected += rejected;
}

}  // namespace hsvsim::golden
