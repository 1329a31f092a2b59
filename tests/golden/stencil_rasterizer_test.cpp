// The per-pixel stencil rasterizer (SIMD groups of four, the last one masked) against the
// per-pixel definition: coverage by the edge functions, LESS against the stored depth, the
// two-sided wrapping stencil operation and the depth-bounds test, with its counters.

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/stencil_op.h"
#include "golden/stencil_rasterizer.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

struct Expected {
  explicit Expected(std::size_t pixels) : stencil(pixels, kStencilClear) {}
  std::vector<std::uint8_t> stencil;
  std::uint64_t processed = 0, writes = 0, rejected = 0;
};

// Applies triangle t to `e` over the pixels `inside(px, py)` admits, pixel by pixel.
template <typename Inside>
void applyPerPixel(const RasterTriangle& t, StencilMethod method, const DepthBuffer& depth,
                   const DepthBounds* bounds, Inside&& inside, Expected& e) {
  for (std::int32_t py = t.bounds.y0; py < t.bounds.y1; ++py) {
    for (std::int32_t px = t.bounds.x0; px < t.bounds.x1; ++px) {
      if (!inside(px, py) || !t.covers(px, py)) continue;
      const float stored = depth.at(px, py);
      if (bounds && (stored < bounds->zmin || stored > bounds->zmax)) {
        ++e.rejected;
        continue;
      }
      ++e.processed;
      const std::int8_t d = stencilDelta(method, t.front_facing, t.depthAt(px, py) < stored);
      e.writes += d != 0;
      std::uint8_t& s = e.stencil[static_cast<std::size_t>(py) * depth.width() + px];
      s = static_cast<std::uint8_t>(s + d);
    }
  }
}

void expectSame(const Expected& e, const StencilBuffer& s, const Counters& c, const char* what,
                std::uint64_t seed) {
  ASSERT_EQ(s.value, e.stencil) << what << ", seed " << seed;
  EXPECT_EQ(c.shadow_pixels_processed, e.processed) << what << ", seed " << seed;
  EXPECT_EQ(c.shadow_stencil_reads, e.processed) << what << ", seed " << seed;
  EXPECT_EQ(c.shadow_stencil_writes, e.writes) << what << ", seed " << seed;
  EXPECT_EQ(c.shadow_pixels_bounds_rejected, e.rejected) << what << ", seed " << seed;
  EXPECT_EQ(c.shadow_z_reads, e.processed + e.rejected) << what << ", seed " << seed;
}

// Widths of every residue mod 4, so that spans end in every lane and at the row's end.
std::uint32_t widthOf(std::uint64_t seed) {
  return static_cast<std::uint32_t>(61 + seed % 9);
}

TEST(StencilRasterizer, MatchesThePerPixelDefinitionOverWholeTriangles) {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Frame f = test::randomFrame(seed, widthOf(seed), 47);
    const FrameContext ctx(f);
    for (const bool with_bounds : {false, true}) {
      StencilBuffer s(f.width, f.height);
      Counters c;
      Expected e(s.value.size());
      for (const PreparedVolume& v : ctx.volumes) {
        const DepthBounds* bounds = with_bounds ? &v.bounds : nullptr;
        for (const RasterTriangle& t : v.triangles) {
          rasterizeStencil(t, t.bounds, v.method, ctx.depth, bounds, s, c);
          applyPerPixel(
              t, v.method, ctx.depth, bounds, [](std::int32_t, std::int32_t) { return true; }, e);
        }
      }
      expectSame(e, s, c, with_bounds ? "with depth bounds" : "without depth bounds", seed);
    }
  }
}

TEST(StencilRasterizer, TouchesOnlyTheSelectedTiles) {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Frame f = test::randomFrame(seed, widthOf(seed), 43);
    const FrameContext ctx(f);
    const std::uint32_t ts = 4u << (seed % 4);  // 4, 8, 16, 32
    const std::int32_t tiles_x = static_cast<std::int32_t>((f.width + ts - 1) / ts);
    const std::int32_t tiles_y = static_cast<std::int32_t>((f.height + ts - 1) / ts);
    std::mt19937 rng(static_cast<std::uint32_t>(seed));
    TileSelection selection(tiles_x, tiles_y, static_cast<std::int32_t>(ts));
    std::vector<std::uint8_t> picked(static_cast<std::size_t>(tiles_x) * tiles_y);
    StencilBuffer s(f.width, f.height);
    Counters c;
    Expected e(s.value.size());
    for (const PreparedVolume& v : ctx.volumes) {
      for (const RasterTriangle& t : v.triangles) {
        selection.clear();
        for (std::int32_t ty = 0; ty < tiles_y; ++ty) {
          for (std::int32_t tx = 0; tx < tiles_x; ++tx) {
            picked[static_cast<std::size_t>(ty) * tiles_x + tx] = rng() % 3 == 0;
            if (picked[static_cast<std::size_t>(ty) * tiles_x + tx]) selection.select(tx, ty);
          }
        }
        rasterizeStencil(t, selection, v.method, ctx.depth, nullptr, s, c);
        applyPerPixel(
            t, v.method, ctx.depth, nullptr,
            [&](std::int32_t px, std::int32_t py) {
              return picked[static_cast<std::size_t>(py / static_cast<std::int32_t>(ts)) * tiles_x +
                            px / static_cast<std::int32_t>(ts)] != 0;
            },
            e);
      }
    }
    expectSame(e, s, c, "selected tiles", seed);
  }
}

}  // namespace
}  // namespace hsvsim::golden
