// Homogeneous clipping: w = 0 vertices (extrusion to infinity), near-plane crossings and
// triangles behind the eye, checked against a double-precision ray cast of the triangle.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "golden/clipper.h"
#include "golden/pixel_coverage.h"
#include "golden/triangle_setup.h"
#include "support/test_frames.h"

namespace hsvsim::golden {
namespace {

constexpr std::uint32_t kW = 96, kH = 64;

// Solves for the point of the homogeneous triangle seen through pixel centre (px, py):
// a v0 + b v1 + c v2 with x/w, y/w on the pixel centre; returns whether it exists with
// a, b, c >= 0 (inside, margin-free) and satisfies -w <= z <= w with w > 0.
// margin > 0 demands that the point be at least that far from every edge (barycentric).
int rayCastInside(const ClipTriangle& t, int px, int py, double margin) {
  const double xn = 2.0 * (px + 0.5) / kW - 1.0, yn = 2.0 * (py + 0.5) / kH - 1.0;
  // Rows: x - xn*w = 0, y - yn*w = 0, a + b + c = 1 (scale fixed afterwards).
  double m[3][3];
  for (int i = 0; i < 3; ++i) {
    m[0][i] = t.v[i].x - xn * t.v[i].w;
    m[1][i] = t.v[i].y - yn * t.v[i].w;
    m[2][i] = 1.0;
  }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (std::fabs(det) < 1e-12) return -1;  // ray in the triangle's plane: undecided
  // Cramer's rule with right-hand side (0, 0, 1).
  const double a = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  const double b = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  const double c = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  double w = 0, z = 0;
  for (int i = 0; i < 3; ++i) {
    const double k = i == 0 ? a : (i == 1 ? b : c);
    w += k * t.v[i].w;
    z += k * t.v[i].z;
  }
  // The homogeneous point is defined up to sign: pick w > 0.
  double s = w < 0 ? -1.0 : 1.0;
  const double sa = s * a, sb = s * b, sc = s * c, sw = s * w, sz = s * z;
  const double lo = std::min({sa, sb, sc});
  const double total = std::fabs(sa) + std::fabs(sb) + std::fabs(sc);
  if (sw <= 0) return 0;
  if (std::fabs(lo) < margin * total || std::fabs(sz + sw) < margin * sw ||
      std::fabs(sw - sz) < margin * sw)
    return -1;  // too close to an edge or a clip plane to call
  return lo > 0 && sz >= -sw && sz <= sw ? 1 : 0;
}

void expectMatchesRayCast(const ClipTriangle& t, const char* what, int case_no) {
  const auto counts = test::coverageCount({t}, kW, kH);
  int checked = 0;
  for (int py = 0; py < static_cast<int>(kH); ++py) {
    for (int px = 0; px < static_cast<int>(kW); ++px) {
      const int expect = rayCastInside(t, px, py, 2e-3);
      if (expect < 0) continue;
      ++checked;
      ASSERT_EQ(counts[static_cast<std::size_t>(py) * kW + px], expect)
          << what << " case " << case_no << " pixel (" << px << ", " << py << ")";
    }
  }
  EXPECT_GT(checked, static_cast<int>(kW * kH / 2)) << what << " case " << case_no;
}

glm::vec4 randomVertex(std::mt19937& rng, float w_lo, float w_hi) {
  std::uniform_real_distribution<float> xy(-1.5f, 1.5f), z(-1.2f, 1.2f), w(w_lo, w_hi);
  const float ww = w(rng);
  return {xy(rng) * std::fabs(ww) + 0.01f, xy(rng) * std::fabs(ww), z(rng) * std::fabs(ww), ww};
}

TEST(Clipping, VerticesAtInfinityRasterizeAsTheProjectiveTriangle) {
  std::mt19937 rng(11);
  for (int i = 0; i < 300; ++i) {
    ClipTriangle t{{randomVertex(rng, 0.5f, 2.0f), randomVertex(rng, 0.5f, 2.0f),
                    randomVertex(rng, 0.5f, 2.0f)}};
    // Extrude one or two vertices to infinity, like a shadow volume's side.
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    for (int k = 0; k < 1 + i % 2; ++k) t.v[k] = {d(rng), d(rng), d(rng) * 0.2f, 0.0f};
    expectMatchesRayCast(t, "w = 0", i);
  }
}

TEST(Clipping, NearPlaneCrossingsKeepOnlyTheVisiblePart) {
  std::mt19937 rng(12);
  for (int i = 0; i < 300; ++i) {
    ClipTriangle t{{randomVertex(rng, 0.3f, 2.0f), randomVertex(rng, -2.0f, 2.0f),
                    randomVertex(rng, -2.0f, 2.0f)}};
    t.v[1].z = -1.5f * std::fabs(t.v[1].w) - 0.1f;  // in front of the near plane... behind it
    expectMatchesRayCast(t, "near crossing", i);
  }
}

TEST(Clipping, TriangleWhollyBehindTheEyeCoversNothing) {
  std::mt19937 rng(13);
  for (int i = 0; i < 200; ++i) {
    ClipTriangle t{{randomVertex(rng, -3.0f, -0.1f), randomVertex(rng, -3.0f, -0.1f),
                    randomVertex(rng, -3.0f, -0.1f)}};
    for (auto& v : t.v) v.z = std::fabs(v.w) * 0.5f;  // z > -w: only w < 0 excludes it
    const auto counts = test::coverageCount({t}, kW, kH);
    for (int c : counts) ASSERT_EQ(c, 0) << "case " << i;
  }
}

TEST(Clipping, SharedEdgesClipToIdenticalPoints) {
  // A quad crossing the near plane, split along a diagonal that is itself clipped: the
  // two halves must meet without gaps or overlaps.
  const glm::vec4 a{-2.0f, -1.0f, -3.0f, 1.0f}, b{2.0f, -1.0f, 0.5f, 1.0f},
      c{2.0f, 1.0f, 0.5f, 1.0f}, d{-2.0f, 1.0f, -3.0f, 1.0f};
  const auto counts = test::coverageCount({{{a, b, c}}, {{a, c, d}}}, kW, kH);
  const auto whole = test::coverageCount({{{b, c, d}}, {{b, d, a}}}, kW, kH);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    ASSERT_LE(counts[i], 1) << "pixel " << i;
    ASSERT_EQ(counts[i], whole[i]) << "pixel " << i;
  }
}

TEST(Clipping, ClippedPolygonLiesInsideTheClipVolume) {
  std::mt19937 rng(14);
  const float g = guardBandNdc(kW);
  for (int i = 0; i < 2000; ++i) {
    const ClipTriangle t{{randomVertex(rng, -2.0f, 2.0f), randomVertex(rng, -1.0f, 2.0f),
                          randomVertex(rng, 0.0f, 0.0f)}};
    const ClippedPolygon p = clipTriangle(t, g, g);
    // Interpolation rounds relative to the magnitude of the input coordinates.
    float magnitude = 0.0f;
    for (const auto& v : t.v) {
      for (int c = 0; c < 4; ++c) magnitude = std::max(magnitude, std::fabs(v[c]));
    }
    const float tol = 1e-6f * magnitude;
    for (int k = 0; k < p.count; ++k) {
      const glm::vec4& v = p.v[k];
      ASSERT_GT(v.w, 0.0f);
      ASSERT_GE(v.z, -v.w - tol);
      ASSERT_LE(v.z, v.w + tol);
      ASSERT_LE(std::fabs(v.x), g * v.w + g * tol);
    }
  }
}

}  // namespace
}  // namespace hsvsim::golden
