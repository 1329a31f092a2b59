#include "golden/clipper.h"

#include <cmath>

namespace hsvsim::golden {
namespace {

constexpr int kPlaneCount = 6;

// Signed distance of v to clip plane p; the inside is >= 0.
float planeDistance(int p, const glm::vec4& v, float gx, float gy) {
  switch (p) {
    case 0:
      return v.w + v.z;  // near
    case 1:
      return v.w - v.z;  // far
    case 2:
      return gx * v.w + v.x;
    case 3:
      return gx * v.w - v.x;
    case 4:
      return gy * v.w + v.y;
    default:
      return gy * v.w - v.y;
  }
}

bool lexicographicallyLess(const glm::vec4& a, const glm::vec4& b) {
  for (int i = 0; i < 4; ++i) {
    if (a[i] != b[i]) return a[i] < b[i];
  }
  return false;
}

// Interpolates from the outside vertex towards the inside one, whichever polygon edge
// direction we are walking: a shared edge then yields bit-identical points in both of
// the triangles that share it, which keeps clipped meshes watertight.
glm::vec4 intersect(const glm::vec4& out, float d_out, const glm::vec4& in, float d_in) {
  const float t = d_out / (d_out - d_in);
  return out + t * (in - out);
}

}  // namespace

float guardBandNdc(std::uint32_t viewport_extent) {
  return 65536.0f / static_cast<float>(viewport_extent);
}

int canonicalFirstVertex(const ClipTriangle& tri) {
  int first = 0;
  for (int i = 1; i < 3; ++i) {
    if (lexicographicallyLess(tri.v[i], tri.v[first])) first = i;
  }
  return first;
}

ClippedPolygon clipTriangle(const ClipTriangle& tri, float guard_x, float guard_y) {
  ClippedPolygon poly;
  const int first = canonicalFirstVertex(tri);
  constexpr EdgeOrigin kInputEdges[3] = {EdgeOrigin::Input0, EdgeOrigin::Input1,
                                         EdgeOrigin::Input2};
  // in_edge[i]: origin of the edge that ends at v[i] (from v[i-1]).
  std::array<EdgeOrigin, kMaxClippedVertices> in_edge{};
  for (int i = 0; i < 3; ++i) {
    const int src = (first + i) % 3;
    poly.v[i] = tri.v[src];
    in_edge[i] = kInputEdges[(src + 2) % 3];
  }
  poly.count = 3;

  for (int p = 0; p < kPlaneCount && poly.count > 0; ++p) {
    std::array<float, kMaxClippedVertices> d{};
    bool any_out = false;
    for (int i = 0; i < poly.count; ++i) {
      d[i] = planeDistance(p, poly.v[i], guard_x, guard_y);
      // NaN distances cannot occur for finite input; treat them as outside regardless.
      if (!(d[i] >= 0.0f)) any_out = true;
    }
    if (!any_out) continue;

    ClippedPolygon next;
    std::array<EdgeOrigin, kMaxClippedVertices> next_in{};
    auto emit = [&](const glm::vec4& v, EdgeOrigin o) {
      next.v[next.count] = v;
      next_in[next.count] = o;
      ++next.count;
    };
    for (int i = 0; i < poly.count; ++i) {
      const int prev = (i + poly.count - 1) % poly.count;
      const bool prev_in = d[prev] >= 0.0f;
      const bool cur_in = d[i] >= 0.0f;
      if (prev_in && cur_in) {
        emit(poly.v[i], in_edge[i]);
      } else if (prev_in) {
        emit(intersect(poly.v[i], d[i], poly.v[prev], d[prev]), in_edge[i]);
      } else if (cur_in) {
        emit(intersect(poly.v[prev], d[prev], poly.v[i], d[i]), EdgeOrigin::ClipPlane);
        emit(poly.v[i], in_edge[i]);
      }
    }
    poly.v = next.v;
    poly.count = next.count;
    in_edge = next_in;
    if (poly.count < 3) poly.count = 0;
  }

  // Only the homogeneous origin survives clipping with w <= 0; it has no position.
  for (int i = 0; i < poly.count; ++i) {
    if (!(poly.v[i].w > 0.0f)) {
      poly.count = 0;
      break;
    }
  }
  for (int i = 0; i < poly.count; ++i) {
    poly.edge[i] = in_edge[(i + 1) % poly.count];
  }
  return poly;
}

}  // namespace hsvsim::golden
