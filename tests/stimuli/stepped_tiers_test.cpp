// The stepped tiers solid: closed, every edge shared by two triangles in opposite directions,
// wound outward (its signed volume is the volume of the faceted staircase sweep).

#include "stimuli/stepped_tiers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

namespace {

using hsvsim::stimuli::appendSteppedTiers;
using hsvsim::stimuli::PosedMesh;
using hsvsim::stimuli::SteppedTiers;

constexpr SteppedTiers kTiers{6, 48, 5.0f, 0.45f, 0.9f};

PosedMesh tiers(const SteppedTiers& t) {
  PosedMesh m;
  appendSteppedTiers(m, t);
  return m;
}

TEST(SteppedTiers, EveryEdgeIsSharedOnceInEachDirection) {
  const PosedMesh m = tiers(kTiers);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : m.triangles) {
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << "-" << edge.second;
    const auto reverse = directed.find({edge.second, edge.first});
    ASSERT_NE(reverse, directed.end()) << edge.first << "-" << edge.second << " is open";
  }
}

TEST(SteppedTiers, WoundOutwardWithTheVolumeOfTheFacetedSweep) {
  const PosedMesh m = tiers(kTiers);
  double signed_volume = 0;
  for (const auto& t : m.triangles) {
    signed_volume +=
        glm::dot(glm::dvec3(m.positions[t[0]]),
                 glm::cross(glm::dvec3(m.positions[t[1]]), glm::dvec3(m.positions[t[2]]))) /
        6.0;
  }
  // Each segment is flat: between radii a and b it covers sin(pi / S) (b^2 - a^2) / 2.
  const double segment = std::sin(3.14159265358979 / kTiers.segments) / 2.0;
  double expected = 0;
  for (int k = 0; k < kTiers.rings; ++k) {
    const double a = kTiers.inner_radius + k * kTiers.step_depth, b = a + kTiers.step_depth;
    expected += kTiers.segments * segment * (b * b - a * a) * (k + 1) * kTiers.step_height;
  }
  EXPECT_NEAR(signed_volume, expected, 1e-4 * expected);
}

TEST(SteppedTiers, TriangleCountIsTheSweptProfileAndTwoCaps) {
  const PosedMesh m = tiers(kTiers);
  // Profile of 3 * rings + 1 edges, two triangles per edge and segment; each cap has two
  // triangles under the first tread and three under each other.
  const std::size_t profile = 3 * kTiers.rings + 1;
  const std::size_t cap = 2 + 3 * (kTiers.rings - 1);
  EXPECT_EQ(m.triangles.size(), 2 * profile * kTiers.segments + 2 * cap);
  EXPECT_EQ(m.positions.size(), profile * (kTiers.segments + 1));
}

}  // namespace
