#pragma once
// Shadow volumes of planar convex polygon casters from a point or directional light,
// extruded to infinity (w = 0): light cap, dark cap and side quads, all facing outwards.
// The stimuli issue adds silhouette-based volumes of whole meshes; this covers the
// procedural scenes.

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "golden/frame.h"

namespace hsvsim::stimuli {

// The closed volume swept from the convex polygon `near` to `far` (vertex i to vertex i):
// near cap, far cap (left out when all far vertices coincide) and side quads. `near` must
// wind counter-clockwise seen from outside the volume, i.e. from the side away from far.
std::vector<std::array<glm::vec4, 3>> sweptPolygonVolume(const std::vector<glm::vec4>& near,
                                                         const std::vector<glm::vec4>& far);

// World-space volume triangles (homogeneous, w = 0 at infinity) of a convex polygon.
// The polygon's winding does not matter; it is oriented towards the light here.
std::vector<std::array<glm::vec4, 3>> polygonShadowVolume(std::vector<glm::vec3> polygon,
                                                          const glm::vec4& light);

// Whether every vertex lies strictly in front of the near plane in clip space: the volume,
// a positive combination of its vertices, then never reaches the near plane, and Z-pass
// is safe.
bool clearOfNearPlane(const std::vector<golden::ClipTriangle>& triangles);

// The window-space depth range the volume covers after clipping, as the golden model
// rasterizes it: valid depth bounds for DB. Empty volumes get [0, 1].
golden::DepthBounds clippedDepthRange(const std::vector<golden::ClipTriangle>& triangles,
                                      std::uint32_t width, std::uint32_t height);

// The window-space area, in pixels, that the volume's triangles cover after clipping,
// counted once per triangle (a volume seen from outside covers its footprint twice).
double clippedScreenArea(const std::vector<golden::ClipTriangle>& triangles, std::uint32_t width,
                         std::uint32_t height);

}  // namespace hsvsim::stimuli
