#pragma once
// Shadow volumes of triangle meshes: welded vertices, the light-facing triangles, and
// their silhouette found by counting, so that open and non-manifold meshes (holes like
// Suzanne's eyes, Sponza's walls, two-sided planes) still give every ray the right net
// count: each light-facing triangle stands for its own closed prism, and the side quad of
// an edge is emitted as many times, and with the orientation, that the edge's signed
// multiplicity over the light-facing triangles says. Prisms of neighbouring triangles share
// their sides, which cancel. Extrusion is to infinity (w = 0).

#include <array>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "golden/frame.h"
#include "stimuli/gltf_model.h"

namespace hsvsim::stimuli {

struct MeshVolume {
  // World-space triangles, counter-clockwise seen from outside the volume: the light cap
  // first, then the dark cap, then the sides.
  std::vector<std::array<glm::vec4, 3>> triangles;
  std::size_t light_cap = 0, dark_cap = 0, sides = 0;  // triangle counts
  bool two_sided = false;  // the mesh is open or non-manifold: all its triangles occlude
};

// The side quads by edge (the welded vertex ids of each silhouette edge, ascending), or
// chained along the silhouette's loops, each quad after the one it shares a vertex with.
enum class SideOrder { ByEdge, SilhouetteLoop };

// The volume of `mesh` (world space) from `light` (w = 0: directional). With caps, the
// light cap (the occluding triangles) and the dark cap are included, as Z-fail needs;
// without, only the side quads (Z-pass with the eye outside the volume). The dark cap is
// at infinity, or for a point light with `range` > 0 at that distance from the light (the
// attenuation range; parts of the caster beyond it cast no shadow there).
MeshVolume meshShadowVolume(const PosedMesh& mesh, const glm::vec4& light, bool caps,
                            float range = 0.0f, SideOrder order = SideOrder::ByEdge);

}  // namespace hsvsim::stimuli
