#pragma once
// Half-ring seating as one closed solid: a staircase cross-section (ring r rises to
// (r + 1) * step_height) swept around half a circle, welded, so that no walls lie between
// neighbouring seats. Such walls, where the seats are separate boxes, are light-facing on
// one side only and so cast silhouette edges inside the seating's own shadow.

#include "stimuli/gltf_model.h"

namespace hsvsim::stimuli {

struct SteppedTiers {
  int rings = 4, segments = 24;
  float inner_radius = 4.0f, step_height = 0.4f, step_depth = 0.8f;
};

// Appends the solid's triangles, counter-clockwise seen from outside, to `m`.
void appendSteppedTiers(PosedMesh& m, const SteppedTiers& t);

}  // namespace hsvsim::stimuli
