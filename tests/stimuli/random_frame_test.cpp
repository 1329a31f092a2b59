// The constrained-random frames of `hsvsim verify` (stimuli/random_frame.h): the seed alone
// fixes the frame, and each weight makes what it names: every volume shape on its own, the
// per-volume and per-vertex chances at 0 and 1, and the many-volumes chance.

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <gtest/gtest.h>

#include "stimuli/random_frame.h"
#include "stimuli/shadow_volume_builder.h"

namespace hsvsim::stimuli {
namespace {

constexpr int kSeeds = 40;

// Weights with every volume shape at 0: a test turns on the one it looks at.
RandomFrameWeights noShapes() {
  RandomFrameWeights w;
  w.prism = w.infinite = w.near_crossing = w.tiny = w.huge = w.degenerate = w.edge_aligned =
      w.open = w.wrap = 0.0;
  return w;
}

golden::Frame frameOf(std::uint64_t seed, const RandomFrameWeights& w, std::uint32_t tile = 8) {
  RandomFrameOptions o;
  o.seed = seed;
  o.width = 96;
  o.height = 80;
  o.tile_size = tile;
  o.weights = w;
  return makeRandomFrame(o);
}

bool sameTriangles(const std::vector<golden::ClipTriangle>& a,
                   const std::vector<golden::ClipTriangle>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(),
                    [](const golden::ClipTriangle& x, const golden::ClipTriangle& y) {
                      return x.v == y.v;
                    });
}

bool sameFrame(const golden::Frame& a, const golden::Frame& b) {
  if (a.width != b.width || a.height != b.height || !sameTriangles(a.occluders, b.occluders) ||
      a.volumes.size() != b.volumes.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.volumes.size(); ++i) {
    const golden::ShadowVolume &x = a.volumes[i], &y = b.volumes[i];
    if (x.id != y.id || x.method != y.method || x.bounds.has_value() != y.bounds.has_value() ||
        !sameTriangles(x.triangles, y.triangles)) {
      return false;
    }
  }
  return true;
}

// Whether `holds` is true of every volume of the frames of the first seeds.
void expectEveryVolume(const RandomFrameWeights& w, const char* what,
                       const std::function<bool(const golden::ShadowVolume&)>& holds) {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const golden::Frame f = frameOf(seed, w);
    ASSERT_FALSE(f.volumes.empty());
    for (const golden::ShadowVolume& v : f.volumes) {
      EXPECT_TRUE(holds(v)) << what << ": seed " << seed << ", volume " << v.id;
    }
  }
}

bool anyVertex(const golden::ShadowVolume& v, const std::function<bool(const glm::vec4&)>& p) {
  return std::any_of(v.triangles.begin(), v.triangles.end(), [&](const golden::ClipTriangle& t) {
    return std::any_of(t.v.begin(), t.v.end(), p);
  });
}

// The window-space extent of a volume's finite vertices, in pixels: max of width and height.
float windowExtent(const golden::ShadowVolume& v, const golden::Frame& f) {
  float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
  for (const auto& t : v.triangles) {
    for (const auto& p : t.v) {
      if (p.w == 0.0f) continue;
      const float x = (p.x / p.w + 1.0f) * 0.5f * static_cast<float>(f.width);
      const float y = (p.y / p.w + 1.0f) * 0.5f * static_cast<float>(f.height);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  return std::max(x1 - x0, y1 - y0);
}

TEST(RandomFrame, TheSeedAloneFixesTheFrame) {
  const RandomFrameWeights w;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    EXPECT_TRUE(sameFrame(frameOf(seed, w), frameOf(seed, w))) << seed;
    EXPECT_FALSE(sameFrame(frameOf(seed, w), frameOf(seed + 1, w))) << seed;
  }
}

TEST(RandomFrame, InfiniteVolumesHaveVerticesAtInfinity) {
  RandomFrameWeights w = noShapes();
  w.infinite = 1;
  expectEveryVolume(w, "w = 0 vertex", [](const golden::ShadowVolume& v) {
    return anyVertex(v, [](const glm::vec4& p) { return p.w == 0.0f; });
  });
}

TEST(RandomFrame, NearCrossingVolumesReachInFrontOfTheNearPlaneAndUseZFail) {
  RandomFrameWeights w = noShapes();
  w.near_crossing = 1;
  w.zpass = 1;
  expectEveryVolume(w, "in front of the near plane", [](const golden::ShadowVolume& v) {
    return anyVertex(v, [](const glm::vec4& p) { return p.z < -p.w; }) &&
           v.method == golden::StencilMethod::ZFail;
  });
}

TEST(RandomFrame, WrapVolumesHoldMoreCoincidentFacesThanTheStencilCounts) {
  RandomFrameWeights w = noShapes();
  w.wrap = 1;
  expectEveryVolume(w, "at least 256 coincident faces", [](const golden::ShadowVolume& v) {
    return v.triangles.size() >= 256 &&
           std::all_of(v.triangles.begin(), v.triangles.end(),
                       [&](const golden::ClipTriangle& t) { return t.v == v.triangles[0].v; });
  });
}

TEST(RandomFrame, OpenVolumesLackFacesOfTheirPrism) {
  RandomFrameWeights w = noShapes();
  w.open = 1;
  // A closed prism has two caps and three side quads: eight triangles.
  expectEveryVolume(w, "fewer than 8 faces",
                    [](const golden::ShadowVolume& v) { return v.triangles.size() < 8; });
}

TEST(RandomFrame, TinyVolumesStayWithinAFewPixelsAndHugeOnesExceedTheScreen) {
  RandomFrameWeights tiny = noShapes(), huge = noShapes();
  tiny.tiny = 1;
  huge.huge = 1;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const golden::Frame t = frameOf(seed, tiny), h = frameOf(seed, huge);
    for (const auto& v : t.volumes) EXPECT_LE(windowExtent(v, t), 8.0f) << seed;
    float largest = 0;
    for (const auto& v : h.volumes) largest = std::max(largest, windowExtent(v, h));
    EXPECT_GT(largest, 96.0f) << seed;
  }
}

TEST(RandomFrame, DegenerateVolumesHaveACollinearBase) {
  RandomFrameWeights w = noShapes();
  w.degenerate = 1;
  // The base is the near cap, the first triangle: its window-space area is zero.
  expectEveryVolume(w, "zero-area base", [](const golden::ShadowVolume& v) {
    const auto& t = v.triangles[0].v;
    const glm::vec2 a(t[0] / t[0].w), b(t[1] / t[1].w), c(t[2] / t[2].w);
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    return std::fabs(area) < 1e-5f;
  });
}

TEST(RandomFrame, EdgeAlignedVolumesHaveBasesOnTileCorners) {
  RandomFrameWeights w = noShapes();
  w.edge_aligned = 1;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const golden::Frame f = frameOf(seed, w, 16);
    for (const auto& v : f.volumes) {
      for (const auto& p : v.triangles[0].v) {
        const float x = (p.x / p.w + 1.0f) * 0.5f * static_cast<float>(f.width);
        const float y = (p.y / p.w + 1.0f) * 0.5f * static_cast<float>(f.height);
        EXPECT_NEAR(x, 16.0f * std::round(x / 16.0f), 1e-3f) << seed;
        EXPECT_NEAR(y, 16.0f * std::round(y / 16.0f), 1e-3f) << seed;
      }
    }
  }
}

TEST(RandomFrame, AlignedOccluderVerticesSitOnPixelCentresOrTileCorners) {
  RandomFrameWeights w;
  w.aligned = 1;
  w.background = 0;
  std::size_t centres = 0, corners = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const golden::Frame f = frameOf(seed, w);
    for (const auto& t : f.occluders) {
      for (const auto& p : t.v) {
        const float x = (p.x / p.w + 1.0f) * 0.5f * static_cast<float>(f.width);
        const bool centre = std::fabs(x - std::floor(x) - 0.5f) < 1e-3f;
        const bool corner = std::fabs(x - 8.0f * std::round(x / 8.0f)) < 1e-3f;
        EXPECT_TRUE(centre || corner) << "seed " << seed << ": x = " << x;
        centres += centre;
        corners += corner;
      }
    }
  }
  EXPECT_GT(centres, 0u);
  EXPECT_GT(corners, 0u);
}

TEST(RandomFrame, ChancesAtZeroAndOne) {
  RandomFrameWeights zfail, zpass;
  zfail.zpass = 0;
  zfail.no_bounds = 1;
  zfail.many_volumes = 0;
  zpass.zpass = 1;
  zpass.no_bounds = 0;
  zpass.many_volumes = 1;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const golden::Frame a = frameOf(seed, zfail), b = frameOf(seed, zpass);
    EXPECT_LE(a.volumes.size(), 8u);
    EXPECT_GE(b.volumes.size(), 16u);
    for (const auto& v : a.volumes) {
      EXPECT_EQ(v.method, golden::StencilMethod::ZFail);
      EXPECT_FALSE(v.bounds.has_value());
    }
    for (const auto& v : b.volumes) {
      EXPECT_EQ(v.method == golden::StencilMethod::ZPass, clearOfNearPlane(v.triangles));
      EXPECT_TRUE(v.bounds.has_value());
    }
  }
}

TEST(RandomFrame, NoShapeWithAWeightIsAnError) {
  EXPECT_THROW(frameOf(1, noShapes()), std::invalid_argument);
}

}  // namespace
}  // namespace hsvsim::stimuli
