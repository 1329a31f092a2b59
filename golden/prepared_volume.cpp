#include "golden/prepared_volume.h"

#include <cstring>
#include <unordered_map>

namespace hsvsim::golden {
namespace {

// Vertex identity is bit identity of the clip-space coordinates, with -0 folded into +0.
struct VertexKey {
  std::array<std::uint32_t, 4> bits;
  bool operator==(const VertexKey& o) const { return bits == o.bits; }
  bool operator<(const VertexKey& o) const { return bits < o.bits; }
};

VertexKey keyOf(const glm::vec4& v) {
  VertexKey k{};
  for (int i = 0; i < 4; ++i) {
    const float f = v[i] == 0.0f ? 0.0f : v[i];
    std::memcpy(&k.bits[i], &f, sizeof f);
  }
  return k;
}

struct EdgeKey {
  VertexKey a, b;  // a < b
  bool operator==(const EdgeKey& o) const { return a == o.a && b == o.b; }
};

struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t w : k.a.bits) h = (h ^ w) * 1099511628211ull;
    for (std::uint32_t w : k.b.bits) h = (h ^ w) * 1099511628211ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};

}  // namespace

std::vector<std::array<bool, 3>> findOpenEdges(const std::vector<ClipTriangle>& triangles) {
  std::unordered_map<EdgeKey, int, EdgeKeyHash> count;
  count.reserve(triangles.size() * 2);
  std::vector<std::array<EdgeKey, 3>> keys(triangles.size());
  std::vector<std::array<int, 3>> signs(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const VertexKey a = keyOf(triangles[t].v[k]);
      const VertexKey b = keyOf(triangles[t].v[(k + 1) % 3]);
      const bool forward = a < b;
      keys[t][k] = forward ? EdgeKey{a, b} : EdgeKey{b, a};
      signs[t][k] = forward ? 1 : -1;
      // A collapsed edge (a == b) closes against itself.
      if (a == b) signs[t][k] = 0;
      count[keys[t][k]] += signs[t][k];
    }
  }
  std::vector<std::array<bool, 3>> open(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) open[t][k] = count[keys[t][k]] != 0;
  }
  return open;
}

PreparedVolume prepareVolume(const ShadowVolume& volume, const TriangleSetup& setup) {
  PreparedVolume pv;
  pv.id = volume.id;
  pv.method = volume.method;
  pv.has_bounds = volume.bounds.has_value();
  if (volume.bounds) pv.bounds = *volume.bounds;
  pv.input_triangles = volume.triangles.size();
  const auto open = findOpenEdges(volume.triangles);
  pv.triangles.reserve(volume.triangles.size());
  pv.piece_begin.reserve(volume.triangles.size() + 1);
  for (std::size_t t = 0; t < volume.triangles.size(); ++t) {
    for (bool o : open[t]) pv.open_input_edges += o ? 1 : 0;
    pv.piece_begin.push_back(static_cast<std::uint32_t>(pv.triangles.size()));
    setup.append(volume.triangles[t], open[t], pv.triangles);
  }
  pv.piece_begin.push_back(static_cast<std::uint32_t>(pv.triangles.size()));
  return pv;
}

}  // namespace hsvsim::golden
