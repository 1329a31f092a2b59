#pragma once
// Homogeneous clipping of clip-space triangles (OpenGL 4.5, section 13.7) against the near
// and far planes and a guard band in x and y, before the perspective division. Vertices
// with w = 0 (extrusion to infinity) and w < 0 (behind the eye) are handled here, so
// that setup only ever sees w > 0.

#include <array>
#include <cstdint>

#include <glm/vec4.hpp>

#include "golden/frame.h"

namespace hsvsim::golden {

// Where a polygon edge comes from: one of the three edges of the input triangle
// (edge k runs from vertex k to vertex k+1), a clip plane, or a diagonal of the fan that
// splits a clipped polygon into triangles.
enum class EdgeOrigin : std::uint8_t { Input0, Input1, Input2, ClipPlane, FanDiagonal };

inline constexpr int kMaxClippedVertices = 3 + 6;

// A convex polygon; edge[i] runs from v[i] to v[(i + 1) % count].
struct ClippedPolygon {
  std::array<glm::vec4, kMaxClippedVertices> v{};
  std::array<EdgeOrigin, kMaxClippedVertices> edge{};
  int count = 0;
};

// Half-width of the guard band in NDC units for a viewport of the given size: clipped
// vertices then lie within 2^15 pixels of the viewport centre, which keeps the 8-bit
// sub-pixel edge functions comfortably inside 64-bit integers.
float guardBandNdc(std::uint32_t viewport_extent);

// Clips the triangle; the result has count 0 when nothing is left. The input is first
// rotated so that its lexicographically smallest vertex comes first, which makes the
// result independent of the rotation of the input's vertices.
ClippedPolygon clipTriangle(const ClipTriangle& tri, float guard_x, float guard_y);

// The rotation clipTriangle applies: the index of the vertex it starts from.
int canonicalFirstVertex(const ClipTriangle& tri);

}  // namespace hsvsim::golden
