// Rasterization: watertightness, the tie-break rule, order and rotation independence.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "golden/depth_buffer.h"
#include "golden/raster_triangle.h"
#include "golden/row_spans.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

using test::coverageCount;
using test::windowPoint;

constexpr std::uint32_t kW = 64, kH = 48;

ClipTriangle tri(glm::vec4 a, glm::vec4 b, glm::vec4 c) {
  return {{a, b, c}};
}

// Fixed-seed jittered grid of quads beyond the viewport, each split along a random
// diagonal; some vertices land exactly on pixel centres or tile corners.
std::vector<ClipTriangle> jitteredGrid(std::uint32_t seed, int cells) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const double step_x = (kW + 8.0) / cells, step_y = (kH + 8.0) / cells;
  std::vector<std::vector<glm::vec4>> p(cells + 1, std::vector<glm::vec4>(cells + 1));
  for (int i = 0; i <= cells; ++i) {
    for (int j = 0; j <= cells; ++j) {
      double x = -4.0 + i * step_x + jitter(rng) * step_x;
      double y = -4.0 + j * step_y + jitter(rng) * step_y;
      if (rng() % 3 == 0) x = std::floor(x) + 0.5, y = std::floor(y) + 0.5;  // pixel centre
      if (rng() % 5 == 0) x = 4.0 * std::round(x / 4.0), y = 4.0 * std::round(y / 4.0);
      if (i == 0 || i == cells) x = -4.0 + i * step_x;
      if (j == 0 || j == cells) y = -4.0 + j * step_y;
      p[i][j] = windowPoint(x, y, kW, kH, static_cast<float>(jitter(rng)));
    }
  }
  std::vector<ClipTriangle> out;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      if (rng() % 2) {
        out.push_back(tri(p[i][j], p[i + 1][j], p[i + 1][j + 1]));
        out.push_back(tri(p[i][j], p[i + 1][j + 1], p[i][j + 1]));
      } else {
        out.push_back(tri(p[i][j], p[i + 1][j], p[i][j + 1]));
        out.push_back(tri(p[i + 1][j], p[i + 1][j + 1], p[i][j + 1]));
      }
    }
  }
  return out;
}

TEST(Rasterization, JitteredGridsCoverEveryPixelExactlyOnce) {
  for (std::uint32_t seed = 0; seed < 200; ++seed) {
    const auto counts = coverageCount(jitteredGrid(seed, 3 + seed % 6), kW, kH);
    for (std::size_t i = 0; i < counts.size(); ++i) {
      ASSERT_EQ(counts[i], 1) << "seed " << seed << " pixel (" << i % kW << ", " << i / kW << ")";
    }
  }
}

TEST(Rasterization, FanAroundPixelCentreCoversInteriorExactlyOnce) {
  for (int sides = 3; sides <= 12; ++sides) {
    const double cx = 30.5, cy = 20.5, r = 17.0;
    std::vector<glm::vec4> ring;
    for (int i = 0; i < sides; ++i) {
      const double a = 2.0 * M_PI * i / sides + 0.1 * sides;
      // Every other ring vertex snapped to a pixel centre.
      double x = cx + r * std::cos(a), y = cy + r * std::sin(a);
      if (i % 2 == 0) x = std::floor(x) + 0.5, y = std::floor(y) + 0.5;
      ring.push_back(windowPoint(x, y, kW, kH));
    }
    std::vector<ClipTriangle> fan, other_fan;
    const glm::vec4 centre = windowPoint(cx, cy, kW, kH);
    for (int i = 0; i < sides; ++i) fan.push_back(tri(centre, ring[i], ring[(i + 1) % sides]));
    for (int i = 1; i + 1 < sides; ++i) other_fan.push_back(tri(ring[0], ring[i], ring[i + 1]));
    const auto a = coverageCount(fan, kW, kH);
    const auto b = coverageCount(other_fan, kW, kH);
    EXPECT_EQ(a, b) << sides << " sides: two triangulations of one polygon cover different pixels";
    EXPECT_LE(*std::max_element(a.begin(), a.end()), 1) << sides << " sides";
    EXPECT_EQ(a[static_cast<std::size_t>(20) * kW + 30], 1) << "the shared centre vertex";
  }
}

TEST(Rasterization, CoverageAndDepthIndependentOfOrderRotationAndWinding) {
  std::mt19937 rng(7);
  for (std::uint32_t seed = 0; seed < 50; ++seed) {
    Frame f;
    f.width = kW;
    f.height = kH;
    f.occluders = jitteredGrid(seed, 6);
    const auto more = jitteredGrid(seed + 1000, 5);  // overlapping second layer
    f.occluders.insert(f.occluders.end(), more.begin(), more.end());
    const DepthBuffer reference = renderDepthPrepass(f);
    const auto ref_counts = coverageCount(f.occluders, kW, kH);

    Frame g = f;
    std::shuffle(g.occluders.begin(), g.occluders.end(), rng);
    for (auto& t : g.occluders) {
      std::rotate(t.v.begin(), t.v.begin() + rng() % 3, t.v.end());
      if (rng() % 2) std::swap(t.v[1], t.v[2]);
    }
    const DepthBuffer shuffled = renderDepthPrepass(g);
    EXPECT_EQ(reference.data(), shuffled.data()) << "seed " << seed;
    EXPECT_EQ(ref_counts, coverageCount(g.occluders, kW, kH)) << "seed " << seed;
  }
}

TEST(Rasterization, RowSpansAgreeWithTheEdgeFunctionsAtEveryPixel) {
  std::mt19937 rng(21);
  std::uniform_int_distribution<std::int32_t> coord(-3000, 40 * 256);
  std::uniform_int_distribution<int> snap(0, 3);
  for (int i = 0; i < 20000; ++i) {
    std::array<WindowVertex, 3> v;
    for (auto& w : v) {
      w = {coord(rng), coord(rng), 0.5f};
      // Many vertices on pixel centres, rows and columns: the tie cases.
      if (snap(rng) == 0) w.x = (w.x / 256) * 256;
      if (snap(rng) == 0) w.y = (w.y / 256) * 256;
      if (snap(rng) == 0) w.y = v[0].y;
    }
    const RasterTriangle t = setupTriangle(v, {}, 40, 40);
    const PixelRect rect{0, 0, 40, 40};
    std::vector<int> by_span(40 * 40, 0);
    forEachRowSpan(t, rect, [&](std::int32_t py, std::int32_t x0, std::int32_t x1) {
      for (std::int32_t px = x0; px < x1; ++px) ++by_span[static_cast<std::size_t>(py) * 40 + px];
    });
    for (std::int32_t py = 0; py < 40; ++py) {
      for (std::int32_t px = 0; px < 40; ++px) {
        ASSERT_EQ(by_span[static_cast<std::size_t>(py) * 40 + px], t.covers(px, py) ? 1 : 0)
            << "case " << i << " pixel (" << px << ", " << py << ")";
      }
    }
  }
}

// Regression: llvmpipe's convention for a framebuffer object, measured through OSMesa: a
// pixel centre on a left or bottom edge is covered, on a right or top edge it is not.
TEST(Rasterization, TieBreakRuleIncludesLeftAndBottomEdges) {
  auto covered = [](std::array<double, 6> w, int px, int py) {
    const auto c =
        coverageCount({tri(windowPoint(w[0], w[1], 16, 16), windowPoint(w[2], w[3], 16, 16),
                           windowPoint(w[4], w[5], 16, 16))},
                      16, 16);
    return c[static_cast<std::size_t>(py) * 16 + px];
  };
  EXPECT_EQ(covered({4.5, 2.3, 12.3, 7.1, 4.5, 12.2}, 4, 5), 1);    // left edge
  EXPECT_EQ(covered({10.5, 2.3, 10.5, 12.2, 3.3, 7.1}, 10, 5), 0);  // right edge
  EXPECT_EQ(covered({2.3, 3.5, 12.4, 3.5, 7.1, 12.2}, 7, 3), 1);    // bottom edge
  EXPECT_EQ(covered({12.4, 10.5, 2.3, 10.5, 7.1, 1.2}, 7, 10), 0);  // top edge
  EXPECT_EQ(covered({4.5, 2.3, 4.5, 12.2, 12.3, 7.1}, 4, 5), 1);    // left edge, clockwise
  EXPECT_EQ(covered({2.3, 3.5, 7.1, 12.2, 12.4, 3.5}, 7, 3), 1);    // bottom edge, clockwise
}

TEST(Rasterization, FacingFollowsWindowSpaceWinding) {
  const std::array<WindowVertex, 3> ccw = {{{0, 0, 0.5f}, {2560, 0, 0.5f}, {0, 2560, 0.5f}}};
  const std::array<WindowVertex, 3> cw = {{ccw[0], ccw[2], ccw[1]}};
  EXPECT_TRUE(setupTriangle(ccw, {}, 16, 16).front_facing);
  EXPECT_FALSE(setupTriangle(cw, {}, 16, 16).front_facing);
  const std::array<WindowVertex, 3> flat = {{{0, 0, 0.5f}, {256, 256, 0.5f}, {512, 512, 0.5f}}};
  EXPECT_TRUE(setupTriangle(flat, {}, 16, 16).degenerate);
}

TEST(Rasterization, DepthPlaneInterpolatesVertexDepths) {
  // z = x / 16 over the viewport; at pixel centres exactly representable.
  const std::array<WindowVertex, 3> v = {{{0, 0, 0.0f, 0.0f, 0.0f},
                                          {16 * 256, 0, 1.0f, 16.0f, 0.0f},
                                          {0, 16 * 256, 0.0f, 0.0f, 16.0f}}};
  const RasterTriangle t = setupTriangle(v, {}, 32, 32);
  EXPECT_EQ(t.depthAt(0, 3), 0.0f);
  EXPECT_EQ(t.depthAt(8, 3), 0.5f);
  EXPECT_EQ(t.depthAt(4, 0), 0.25f);
  EXPECT_EQ(t.depthAt(40, 0), 1.0f) << "clamped to the vertex range";
}

}  // namespace
}  // namespace hsvsim::golden
