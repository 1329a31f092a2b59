#include "testbench/scoreboard.h"

#include "golden/algorithm.h"
#include "golden/mask_comparison.h"

namespace hsvsim::testbench {

std::vector<std::uint32_t> volumesCovering(const golden::FrameContext& ctx, std::int32_t px,
                                           std::int32_t py) {
  std::vector<std::uint32_t> ids;
  for (const golden::PreparedVolume& v : ctx.volumes) {
    for (const golden::RasterTriangle& t : v.triangles) {
      if (t.covers(px, py)) {
        ids.push_back(v.id);
        break;
      }
    }
  }
  return ids;
}

FrameCheck checkFrame(const golden::FrameContext& ctx, const golden::FrameResult& expected,
                      const golden::FrameResult& actual, bool compare_stencil) {
  FrameCheck check;
  const std::uint32_t ts = expected.options.tile_size;
  const auto stencil =
      compare_stencil
          ? golden::compareMasks(expected.stencil.value, actual.stencil.value, expected.width, ts)
          : std::nullopt;
  const auto mask =
      golden::compareMasks(expected.shadow_mask, actual.shadow_mask, expected.width, ts);
  if (!stencil && !mask) return check;
  check.exact = false;
  check.stencil_pixels = stencil ? stencil->pixels : 0;
  check.mask_pixels = mask ? mask->pixels : 0;
  const golden::MaskDifference& d = stencil ? *stencil : *mask;
  std::string what = stencil ? "stencil" : "shadow mask";
  check.message = "frame " + std::to_string(ctx.frame.index) + ", " +
                  std::string(golden::algorithmLabel(expected.options.algorithm)) + ": " + what +
                  " differs at " + std::to_string(d.pixels) + " pixels, first at pixel (" +
                  std::to_string(d.px) + ", " + std::to_string(d.py) + ") in tile (" +
                  std::to_string(d.tile_x) + ", " + std::to_string(d.tile_y) + "): expected " +
                  std::to_string(d.expected) + ", got " + std::to_string(d.actual);
  if (stencil)
    check.message += "; shadow mask differs at " + std::to_string(check.mask_pixels) + " pixels";
  const auto suspects = volumesCovering(ctx, d.px, d.py);
  check.message += "; volumes covering the pixel:";
  if (suspects.empty()) check.message += " none";
  for (std::size_t i = 0; i < suspects.size(); ++i) {
    check.message += (i ? ", " : " ") + std::to_string(suspects[i]);
  }
  return check;
}

}  // namespace hsvsim::testbench
