// The golden BF model against an external OpenGL implementation: Mesa's llvmpipe through
// OSMesa renders the same clip-space streams. docs/golden.md explains the classes of
// pixels that may still differ; this test bounds them.

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "golden/shadow_renderer.h"
#include "support/test_frames.h"
#include "testbench/osmesa_stencil_renderer.h"

namespace hsvsim::golden {
namespace {

TEST(OpenGlConformance, StencilAndDepthMatchLlvmpipe) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  testbench::OsmesaStencilRenderer gl;
  ASSERT_NE(gl.rendererName().find("llvmpipe"), std::string::npos) << gl.rendererName();
  std::uint64_t pixels = 0, stencil_diff = 0, depth_diff = 0, covered = 0;
  std::uint64_t depth_far_off = 0;  // differing by more than rounding
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const Frame f = test::randomFrame(seed, static_cast<std::uint32_t>(64 + seed % 67),
                                      static_cast<std::uint32_t>(48 + seed % 41));
    const FrameContext ctx(f);
    const FrameResult bf = renderShadows(ctx, {Algorithm::BruteForce, 8});
    const testbench::GlFrameResult ref = gl.render(f);
    for (std::size_t p = 0; p < ref.stencil.size(); ++p) {
      ++pixels;
      covered += ref.depth[p] < 1.0f ? 1 : 0;
      stencil_diff += ref.stencil[p] != bf.stencil.value[p] ? 1 : 0;
      depth_diff += ref.depth[p] != ctx.depth.data()[p] ? 1 : 0;
      depth_far_off +=
          std::fabs(static_cast<double>(ref.depth[p]) - ctx.depth.data()[p]) > 1e-5 ? 1 : 0;
    }
  }
  RecordProperty("pixels", std::to_string(pixels));
  RecordProperty("stencil_differences", std::to_string(stencil_diff));
  RecordProperty("depth_differences", std::to_string(depth_diff));
  RecordProperty("depth_differences_above_1e-5", std::to_string(depth_far_off));
  std::printf(
      "pixels %llu, covered %llu, stencil differs %llu, depth differs %llu (%llu by more than "
      "1e-5)\n",
      static_cast<unsigned long long>(pixels), static_cast<unsigned long long>(covered),
      static_cast<unsigned long long>(stencil_diff), static_cast<unsigned long long>(depth_diff),
      static_cast<unsigned long long>(depth_far_off));
  EXPECT_GT(covered, pixels / 2);
  // Coverage follows the same rule; depth is evaluated differently (a double plane through
  // the unsnapped vertices against llvmpipe's float32 interpolation, docs/golden.md), which
  // flips the depth test where a volume face and an occluder nearly touch.
  EXPECT_LE(stencil_diff, pixels / 50000) << "more than 0.002% of the stencil differs";
  EXPECT_LE(depth_far_off, pixels / 20000) << "more than 0.005% of the depth differs by > 1e-5";
}

}  // namespace
}  // namespace hsvsim::golden
