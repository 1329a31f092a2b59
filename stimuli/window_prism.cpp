#include "stimuli/window_prism.h"

#include <utility>

#include <glm/geometric.hpp>

#include "stimuli/shadow_volume_builder.h"

namespace hsvsim::stimuli {

glm::vec4 windowToClip(const golden::Frame& frame, float xw, float yw, float z_ndc, float w) {
  const float xn = 2.0f * xw / static_cast<float>(frame.width) - 1.0f;
  const float yn = 2.0f * yw / static_cast<float>(frame.height) - 1.0f;
  return {xn * w, yn * w, z_ndc * w, w};
}

std::vector<golden::ClipTriangle> windowPrism(const golden::Frame& frame,
                                              std::array<glm::vec3, 3> base, glm::vec3 offset,
                                              bool to_infinity, const std::array<float, 3>& w) {
  if (to_infinity) offset.z = 0.0f;
  // Wind the base counter-clockwise seen from away from the sweep direction. Window space
  // (x right, y up, depth away from the eye) is left-handed, which flips the sign of the
  // right-handed cross product.
  const glm::vec3 n = glm::cross(base[1] - base[0], base[2] - base[0]);
  if (glm::dot(n, offset) < 0.0f) std::swap(base[1], base[2]);
  std::vector<glm::vec4> near, far;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const glm::vec3& b = base[i];
    near.push_back(windowToClip(frame, b.x, b.y, b.z, w[i]));
    if (to_infinity) {
      const glm::vec4 d = windowToClip(frame, b.x + offset.x, b.y + offset.y, b.z, 1.0f) -
                          windowToClip(frame, b.x, b.y, b.z, 1.0f);
      far.push_back({d.x, d.y, 0.0f, 0.0f});
    } else {
      // A translate of the base: the sides stay planar and the prism untwisted.
      far.push_back(windowToClip(frame, b.x + offset.x, b.y + offset.y, b.z + offset.z, w[i]));
    }
  }
  std::vector<golden::ClipTriangle> tris;
  for (const auto& t : sweptPolygonVolume(near, far)) tris.push_back({t});
  return tris;
}

}  // namespace hsvsim::stimuli
