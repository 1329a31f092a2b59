#pragma once
// An independent reference for shadow tests: a bounding-volume hierarchy over world-space
// triangles with closest-hit and any-hit ray queries (Moller-Trumbore), in double
// precision. Nothing here is shared with the rasterizer.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace hsvsim::test {

struct RayHit {
  double t = 0.0;
  std::uint32_t triangle = 0;
};

class RayCaster {
 public:
  explicit RayCaster(std::vector<std::array<glm::dvec3, 3>> triangles);

  // The closest hit with t in (t_min, t_max).
  std::optional<RayHit> closest(const glm::dvec3& origin, const glm::dvec3& direction, double t_min,
                                double t_max) const;
  // Whether anything is hit with t in (t_min, t_max).
  bool any(const glm::dvec3& origin, const glm::dvec3& direction, double t_min, double t_max) const;

  const std::array<glm::dvec3, 3>& triangle(std::uint32_t i) const { return triangles_[i]; }

 private:
  struct Node {
    glm::dvec3 lo, hi;
    std::uint32_t first = 0, count = 0;  // leaf: triangles [first, first + count)
    std::uint32_t left = 0, right = 0;   // inner: children
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);
  template <bool kAny>
  std::optional<RayHit> trace(const glm::dvec3& o, const glm::dvec3& d, double t_min,
                              double t_max) const;

  std::vector<std::array<glm::dvec3, 3>> triangles_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace hsvsim::test
