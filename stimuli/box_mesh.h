#pragma once
// A closed axis-aligned box as triangles, counter-clockwise seen from outside.

#include <glm/vec3.hpp>

#include "stimuli/gltf_model.h"

namespace hsvsim::stimuli {

inline void appendBox(PosedMesh& m, const glm::vec3& lo, const glm::vec3& hi) {
  const std::uint32_t b = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  }
  constexpr std::uint32_t kFaces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                           {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                           {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& f : kFaces) m.triangles.push_back({b + f[0], b + f[1], b + f[2]});
}

}  // namespace hsvsim::stimuli
