#include "stimuli/shadow_volume_builder.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "golden/fixed_point.h"
#include "golden/triangle_setup.h"

namespace hsvsim::stimuli {

std::vector<std::array<glm::vec4, 3>> sweptPolygonVolume(const std::vector<glm::vec4>& near,
                                                         const std::vector<glm::vec4>& far) {
  std::vector<std::array<glm::vec4, 3>> out;
  const std::size_t n = near.size();
  if (n < 3 || far.size() != n) return out;
  const bool far_is_point =
      std::all_of(far.begin(), far.end(), [&](const glm::vec4& f) { return f == far[0]; });
  for (std::size_t i = 1; i + 1 < n; ++i) out.push_back({near[0], near[i], near[i + 1]});
  if (!far_is_point) {
    for (std::size_t i = 1; i + 1 < n; ++i) out.push_back({far[0], far[i + 1], far[i]});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    out.push_back({near[j], near[i], far[i]});
    if (!far_is_point) out.push_back({near[j], far[i], far[j]});
  }
  return out;
}

std::vector<std::array<glm::vec4, 3>> polygonShadowVolume(std::vector<glm::vec3> c,
                                                          const glm::vec4& light) {
  if (c.size() < 3) return {};
  // Orient the polygon counter-clockwise as seen from the light.
  const glm::vec3 normal = glm::cross(c[1] - c[0], c[2] - c[0]);
  const glm::vec3 to_light = light.w == 0.0f ? glm::vec3(light) : glm::vec3(light) / light.w - c[0];
  if (glm::dot(normal, to_light) < 0.0f) std::reverse(c.begin(), c.end());
  std::vector<glm::vec4> cap(c.size()), dark(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    cap[i] = glm::vec4(c[i], 1.0f);
    // Away from the light, at infinity: P - L for a point light, -L for a directional one.
    dark[i] = light.w == 0.0f ? glm::vec4(-glm::vec3(light), 0.0f)
                              : glm::vec4(c[i] - glm::vec3(light) / light.w, 0.0f);
  }
  return sweptPolygonVolume(cap, dark);
}

bool clearOfNearPlane(const std::vector<golden::ClipTriangle>& triangles) {
  for (const auto& t : triangles) {
    for (const auto& v : t.v) {
      if (!(v.z + v.w > 1e-4f * std::fabs(v.w) + 1e-6f)) return false;
    }
  }
  return true;
}

namespace {

// The volume's triangles clipped and set up in window space, as the golden model has them.
std::vector<golden::RasterTriangle> clippedPieces(
    const std::vector<golden::ClipTriangle>& triangles, std::uint32_t width, std::uint32_t height) {
  const golden::TriangleSetup setup(width, height);
  std::vector<golden::RasterTriangle> pieces;
  for (const auto& t : triangles) setup.append(t, {false, false, false}, pieces);
  return pieces;
}

}  // namespace

golden::DepthBounds clippedDepthRange(const std::vector<golden::ClipTriangle>& triangles,
                                      std::uint32_t width, std::uint32_t height) {
  const std::vector<golden::RasterTriangle> pieces = clippedPieces(triangles, width, height);
  if (pieces.empty()) return {0.0f, 1.0f};
  double lo = 1.0, hi = 0.0;
  for (const auto& p : pieces) {
    lo = std::min(lo, p.z_lo);
    hi = std::max(hi, p.z_hi);
  }
  return {static_cast<float>(lo), static_cast<float>(hi)};
}

double clippedScreenArea(const std::vector<golden::ClipTriangle>& triangles, std::uint32_t width,
                         std::uint32_t height) {
  double twice_area = 0.0;
  for (const golden::RasterTriangle& p : clippedPieces(triangles, width, height)) {
    const double ax = p.x[1] - p.x[0], ay = p.y[1] - p.y[0];
    const double bx = p.x[2] - p.x[0], by = p.y[2] - p.y[0];
    twice_area += std::fabs(ax * by - ay * bx);
  }
  const double subpixel = golden::kSubpixelOne;
  return 0.5 * twice_area / (subpixel * subpixel);
}

}  // namespace hsvsim::stimuli
