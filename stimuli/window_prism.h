#pragma once
// Volumes built directly in window space, for stimuli that aim at pixel centres, tile
// corners and edges: a triangle swept along an offset, each vertex with its own clip w so
// that perspective division is not trivial.

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "golden/frame.h"

namespace hsvsim::stimuli {

// Window position (pixels, y up) and NDC depth to a clip-space vertex with the given w.
glm::vec4 windowToClip(const golden::Frame& frame, float xw, float yw, float z_ndc, float w);

// The closed prism swept from `base` (window x, y in pixels, NDC depth) by `offset` (pixels,
// pixels, NDC depth); with `to_infinity`, swept towards
// infinity (w = 0) in the window direction (offset.x, offset.y) at constant depth, which
// keeps it clear of the far plane and closed. Every face faces outwards: base[1] and base[2]
// trade places where the base winds the other way; w[i] is the clip w of the i-th base
// vertex after that.
std::vector<golden::ClipTriangle> windowPrism(const golden::Frame& frame,
                                              std::array<glm::vec3, 3> base, glm::vec3 offset,
                                              bool to_infinity, const std::array<float, 3>& w);

}  // namespace hsvsim::stimuli
