#include "stimuli/stepped_tiers.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace hsvsim::stimuli {
namespace {

constexpr float kPi = 3.14159265358979f;

// The cross-section in (radius, height), clockwise with radius to the right: up the front of
// the lowest step, over every tread and riser, down the back wall and along the floor, with a floor
// point under every riser so that the end caps triangulate without T-junctions.
std::vector<glm::vec2> profile(const SteppedTiers& t) {
  std::vector<glm::vec2> p;
  const auto radius = [&](int k) { return t.inner_radius + static_cast<float>(k) * t.step_depth; };
  p.push_back({radius(0), 0.0f});
  for (int k = 0; k < t.rings; ++k) {
    const float top = static_cast<float>(k + 1) * t.step_height;
    p.push_back({radius(k), top});
    p.push_back({radius(k + 1), top});
  }
  for (int k = t.rings; k >= 1; --k) p.push_back({radius(k), 0.0f});
  return p;
}

glm::vec3 swept(const glm::vec2& q, float angle) {
  return {q.x * std::cos(angle), q.y, -q.x * std::sin(angle)};
}

// Adds triangle (a, b, c) wound so that its normal points along `outward`.
void pushFacing(PosedMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                const glm::vec3& outward) {
  const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
  if (glm::dot(n, outward) >= 0.0f) {
    m.triangles.push_back({a, b, c});
  } else {
    m.triangles.push_back({a, c, b});
  }
}

}  // namespace

void appendSteppedTiers(PosedMesh& m, const SteppedTiers& t) {
  const std::vector<glm::vec2> p = profile(t);
  const auto n = static_cast<std::uint32_t>(p.size());
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  const auto vertex = [&](int s, std::uint32_t i) {
    return base + static_cast<std::uint32_t>(s) * n + i % n;
  };
  const auto angle = [&](int s) {
    return kPi * static_cast<float>(s) / static_cast<float>(t.segments);
  };
  for (int s = 0; s <= t.segments; ++s) {
    for (const glm::vec2& q : p) m.positions.push_back(swept(q, angle(s)));
  }
  // The swept surface: each profile edge over each segment, facing away from the section
  // (to the left of a clockwise edge).
  for (int s = 0; s < t.segments; ++s) {
    const float middle = 0.5f * (angle(s) + angle(s + 1));
    for (std::uint32_t i = 0; i < n; ++i) {
      const glm::vec2 e = p[(i + 1) % n] - p[i];
      const glm::vec3 outward = swept({-e.y, 0.0f}, middle) + glm::vec3(0.0f, e.x, 0.0f);
      pushFacing(m, vertex(s, i), vertex(s, i + 1), vertex(s + 1, i + 1), outward);
      pushFacing(m, vertex(s, i), vertex(s + 1, i + 1), vertex(s + 1, i), outward);
    }
  }
  // The end caps, column by column under each tread, both facing +z (the solid is at z < 0).
  // Column k: floor points B_k and B_{k+1}, tread ends U_k and T_k, and for k > 0 the top of
  // the previous tread, T_{k-1}, on its left edge.
  const auto floorPoint = [&](int k) { return k == 0 ? 0u : n - static_cast<std::uint32_t>(k); };
  for (int s : {0, t.segments}) {
    const glm::vec3 outward(0.0f, 0.0f, 1.0f);
    for (int k = 0; k < t.rings; ++k) {
      const std::uint32_t left = floorPoint(k), right = floorPoint(k + 1);
      const auto u = static_cast<std::uint32_t>(1 + 2 * k), tread_end = u + 1;
      pushFacing(m, vertex(s, right), vertex(s, tread_end), vertex(s, u), outward);
      if (k == 0) {
        pushFacing(m, vertex(s, right), vertex(s, u), vertex(s, left), outward);
      } else {
        const std::uint32_t previous_tread_end = u - 1;
        pushFacing(m, vertex(s, right), vertex(s, u), vertex(s, previous_tread_end), outward);
        pushFacing(m, vertex(s, right), vertex(s, previous_tread_end), vertex(s, left), outward);
      }
    }
  }
}

}  // namespace hsvsim::stimuli
