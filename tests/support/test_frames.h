#pragma once
// Frames and helpers the golden tests share.

#include <cstdint>
#include <vector>

#include "golden/frame.h"
#include "golden/raster_triangle.h"

namespace hsvsim::test {

// A clip-space vertex (w = 1) at window position (x, y) of a width x height viewport.
glm::vec4 windowPoint(double x, double y, std::uint32_t width, std::uint32_t height,
                      float z_ndc = 0.0f);

// Per-pixel number of triangles covering each pixel centre (row 0 at the bottom).
std::vector<int> coverageCount(const std::vector<golden::ClipTriangle>& tris, std::uint32_t width,
                               std::uint32_t height);

// A small random frame for property tests: adversarial procedural scene.
golden::Frame randomFrame(std::uint64_t seed, std::uint32_t width, std::uint32_t height);

// The pipeline's degraded-configuration frames at 320x256: knights frame 0, then the random
// frames of seeds 101..last_seed (each indexed by its seed).
std::vector<golden::Frame> knightsAndRandomFrames(std::uint64_t last_seed);

}  // namespace hsvsim::test
