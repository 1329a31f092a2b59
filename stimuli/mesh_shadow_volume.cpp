#include "stimuli/mesh_shadow_volume.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace hsvsim::stimuli {
namespace {

struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey& o) const { return bits == o.bits; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

PositionKey keyOf(const glm::vec3& p) {
  PositionKey k{};
  for (int i = 0; i < 3; ++i) {
    const float f = p[i] == 0.0f ? 0.0f : p[i];  // fold -0 into +0
    std::memcpy(&k.bits[i], &f, 4);
  }
  return k;
}

// Away from the light: at infinity (range 0), or to distance `range` from a point light.
glm::vec4 extrude(const glm::vec3& p, const glm::vec4& light, float range) {
  if (light.w == 0.0f) return glm::vec4(-glm::vec3(light), 0.0f);
  const glm::vec3 l = glm::vec3(light) / light.w;
  if (range <= 0.0f) return glm::vec4(p - l, 0.0f);
  const glm::vec3 d = p - l;
  const float len = glm::length(d);
  // A vertex beyond the range stays where it is: its side quad degenerates.
  return glm::vec4(len < range && len > 0.0f ? l + d * (range / len) : p, 1.0f);
}

struct DirectedEdge {
  std::uint32_t from, to;
};

// The silhouette edges chained into loops: from the first edge not yet taken, each next
// edge starts where the last ended (the first such edge not yet taken), until none does.
std::vector<DirectedEdge> inLoopOrder(const std::vector<DirectedEdge>& edges) {
  std::unordered_map<std::uint32_t, std::vector<std::size_t>> starting_at;
  for (std::size_t i = 0; i < edges.size(); ++i) starting_at[edges[i].from].push_back(i);
  std::vector<bool> taken(edges.size(), false);
  std::vector<DirectedEdge> loops;
  loops.reserve(edges.size());
  for (std::size_t first = 0; first < edges.size(); ++first) {
    for (std::size_t e = first; !taken[e];) {
      taken[e] = true;
      loops.push_back(edges[e]);
      for (std::size_t next : starting_at[edges[e].to]) {
        if (!taken[next]) {
          e = next;
          break;
        }
      }
    }
  }
  return loops;
}

}  // namespace

MeshVolume meshShadowVolume(const PosedMesh& mesh, const glm::vec4& light, bool caps, float range,
                            SideOrder order) {
  // Weld by exact position: the silhouette must not see seams of split normals or UVs.
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
  std::vector<glm::vec3> welded;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto [it, inserted] =
        ids.emplace(keyOf(mesh.positions[i]), static_cast<std::uint32_t>(welded.size()));
    if (inserted) welded.push_back(mesh.positions[i]);
    remap[i] = it->second;
  }

  auto edgeKey = [](std::uint32_t p, std::uint32_t q) {
    return p < q ? (std::uint64_t{p} << 32 | q) : (std::uint64_t{q} << 32 | p);
  };
  // A closed, consistently oriented mesh is bounded by its light-facing triangles alone
  // (along any ray from the light, facing and back-facing triangles alternate). An open
  // or non-manifold one is a set of two-sided occluders: its back-facing triangles block
  // light too and are taken turned towards the light.
  bool closed = true;
  {
    std::unordered_map<std::uint64_t, int> closure;
    for (const auto& t : mesh.triangles) {
      const std::uint32_t v[3] = {remap[t[0]], remap[t[1]], remap[t[2]]};
      if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t p = v[k], q = v[(k + 1) % 3];
        closure[edgeKey(p, q)] += p < q ? 1 : -1;
      }
    }
    for (const auto& [key, m] : closure) closed = closed && m == 0;
  }

  MeshVolume out;
  out.two_sided = !closed;
  // Signed multiplicity of each undirected edge over the occluding triangles: +1 for a
  // use a->b with a < b, -1 for b->a.
  std::unordered_map<std::uint64_t, int> multiplicity;
  std::vector<std::array<glm::vec4, 3>> dark_cap;
  for (const auto& t : mesh.triangles) {
    std::uint32_t v[3] = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    const glm::vec3 normal = glm::cross(welded[v[1]] - welded[v[0]], welded[v[2]] - welded[v[0]]);
    const glm::vec3 to_light =
        light.w == 0.0f ? glm::vec3(light) : glm::vec3(light) / light.w - welded[v[0]];
    const float facing = glm::dot(normal, to_light);
    // Edge-on triangles block no light.
    if (facing == 0.0f || std::isnan(facing)) continue;
    if (facing < 0.0f) {
      if (closed) continue;
      std::swap(v[1], v[2]);
    }
    const glm::vec3 a = welded[v[0]], b = welded[v[1]], c = welded[v[2]];
    if (caps) {
      out.triangles.push_back({glm::vec4(a, 1.0f), glm::vec4(b, 1.0f), glm::vec4(c, 1.0f)});
      ++out.light_cap;
      if (light.w != 0.0f) {
        dark_cap.push_back(
            {extrude(a, light, range), extrude(c, light, range), extrude(b, light, range)});
      }
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = v[k], q = v[(k + 1) % 3];
      multiplicity[edgeKey(p, q)] += p < q ? 1 : -1;
    }
  }
  out.dark_cap = dark_cap.size();
  out.triangles.insert(out.triangles.end(), dark_cap.begin(), dark_cap.end());
  // Side quads, in a fixed order so that the same mesh gives the same stream.
  std::vector<std::pair<std::uint64_t, int>> edges(multiplicity.begin(), multiplicity.end());
  std::sort(edges.begin(), edges.end());
  std::vector<DirectedEdge> silhouette;
  for (const auto& [key, m] : edges) {
    std::uint32_t p = static_cast<std::uint32_t>(key >> 32), q = static_cast<std::uint32_t>(key);
    if (m < 0) std::swap(p, q);  // the light-facing triangles use the edge as p->q
    for (int n = 0; n < std::abs(m); ++n) silhouette.push_back({p, q});
  }
  if (order == SideOrder::SilhouetteLoop) silhouette = inLoopOrder(silhouette);
  for (const auto [p, q] : silhouette) {
    // As in sweptPolygonVolume: the side of edge p->q is (q, p, P') and (q, P', Q').
    const glm::vec4 P(welded[p], 1.0f), Q(welded[q], 1.0f);
    const glm::vec4 Pi = extrude(welded[p], light, range), Qi = extrude(welded[q], light, range);
    out.triangles.push_back({Q, P, Pi});
    ++out.sides;
    if (light.w != 0.0f) {
      out.triangles.push_back({Q, Pi, Qi});
      ++out.sides;
    }
  }
  return out;
}

}  // namespace hsvsim::stimuli
