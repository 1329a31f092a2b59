#include "support/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

namespace hsvsim::test {

RayCaster::RayCaster(std::vector<std::array<glm::dvec3, 3>> triangles)
    : triangles_(std::move(triangles)), order_(triangles_.size()) {
  std::iota(order_.begin(), order_.end(), 0u);
  if (!triangles_.empty()) build(0, static_cast<std::uint32_t>(triangles_.size()));
}

std::uint32_t RayCaster::build(std::uint32_t first, std::uint32_t count) {
  Node node;
  node.lo = glm::dvec3(INFINITY);
  node.hi = glm::dvec3(-INFINITY);
  for (std::uint32_t i = first; i < first + count; ++i) {
    for (const auto& v : triangles_[order_[i]])
      node.lo = glm::min(node.lo, v), node.hi = glm::max(node.hi, v);
  }
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(node);
  if (count <= 4) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split of the centroids along the longest axis.
  const glm::dvec3 extent = node.hi - node.lo;
  const int axis =
      extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
  auto centroid = [&](std::uint32_t t) {
    return triangles_[t][0][axis] + triangles_[t][1][axis] + triangles_[t][2][axis];
  };
  const std::uint32_t half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count,
                   [&](std::uint32_t a, std::uint32_t b) { return centroid(a) < centroid(b); });
  const std::uint32_t left = build(first, half);
  const std::uint32_t right = build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

template <bool kAny>
std::optional<RayHit> RayCaster::trace(const glm::dvec3& o, const glm::dvec3& d, double t_min,
                                       double t_max) const {
  if (nodes_.empty()) return std::nullopt;
  const glm::dvec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
  std::optional<RayHit> best;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    // Slab test.
    double t0 = t_min, t1 = best ? best->t : t_max;
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      double ta = (n.lo[a] - o[a]) * inv[a], tb = (n.hi[a] - o[a]) * inv[a];
      if (ta > tb) std::swap(ta, tb);
      if (std::isnan(ta) || std::isnan(tb)) continue;  // parallel and on a slab plane
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      miss = t0 > t1;
    }
    if (miss) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const auto& tri = triangles_[order_[i]];
        const glm::dvec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
        const glm::dvec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::fabs(det) < 1e-300) continue;
        const double inv_det = 1.0 / det;
        const glm::dvec3 s = o - tri[0];
        const double u = glm::dot(s, p) * inv_det;
        if (u < 0.0 || u > 1.0) continue;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) * inv_det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double t = glm::dot(e2, q) * inv_det;
        if (t <= t_min || t >= (best ? best->t : t_max)) continue;
        best = RayHit{t, order_[i]};
        if (kAny) return best;
      }
    } else if (top + 2 <= 128) {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return best;
}

std::optional<RayHit> RayCaster::closest(const glm::dvec3& o, const glm::dvec3& d, double t_min,
                                         double t_max) const {
  return trace<false>(o, d, t_min, t_max);
}

bool RayCaster::any(const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max) const {
  return trace<true>(o, d, t_min, t_max).has_value();
}

}  // namespace hsvsim::test
