#pragma once
// Procedural frames: convex polygon casters floating over a tiled floor, lit by a moving
// point or directional light, seen by a perspective camera with an infinite far plane.
// With `adversarial`, clip-space prisms and occluders whose vertices sit on pixel centres
// and tile corners, edge-on walls and degenerate casters are added: the corner cases the
// exactness tests need. Everything is derived from the seed alone (no std distributions,
// whose output differs between standard libraries).

#include <cstdint>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::stimuli {

struct ProceduralOptions {
  std::uint64_t seed = 1;
  std::uint32_t frame_index = 0;
  std::uint32_t width = 1280;
  std::uint32_t height = 1024;
  int casters = 40;
  int caster_sides_max = 8;          // casters are 3..caster_sides_max-gons
  float caster_radius_scale = 1.0f;  // caster radii are 0.3..1.6 times this
  double zpass_fraction = 0.3;       // of the volumes that may use Z-pass
  bool adversarial = false;
  // Chance that the camera is placed inside the shadow of a caster (Z-fail territory).
  double camera_in_shadow_chance = 0.15;
};

golden::Frame makeProceduralFrame(const ProceduralOptions& options);

// The options of frame `index` of the benchmark stream.
ProceduralOptions benchmarkStreamOptions(std::uint32_t index);

// Frame 0 of the benchmark stream with `casters` large hexagon-or-smaller casters (three
// times the usual radius) at width x height: the synthetic frames of
// tests/report/bound_test.cpp and bench/bound_frame_bench.cpp.
ProceduralOptions largeCasterOptions(std::uint32_t width, std::uint32_t height, int casters);

// The benchmark stream (bench/golden_bench.cpp): 4 frames of a light circling over 120
// convex casters at 1280x1024, at least 20k shadow-volume triangles per frame.
std::vector<golden::Frame> makeBenchmarkStream();

}  // namespace hsvsim::stimuli
