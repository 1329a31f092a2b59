#include "golden/depth_bounds_precondition.h"

#include <cstdio>
#include <vector>

#include "golden/prepared_volume.h"
#include "golden/triangle_setup.h"

namespace hsvsim::golden {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

}  // namespace

std::optional<std::string> depthBoundsViolation(const ShadowVolume& volume, std::uint32_t width,
                                                std::uint32_t height) {
  if (!volume.bounds) return std::nullopt;
  const std::string name = "volume " + std::to_string(volume.id);
  const auto triangle = [](std::size_t i) { return " (triangle " + std::to_string(i) + ")"; };

  // Closed: every edge used as often in one direction as in the other. Z-pass volumes are
  // left uncapped by design (the caster closes them), so only Z-fail ones must be.
  const std::vector<std::array<bool, 3>> open = volume.method == StencilMethod::ZFail
                                                    ? findOpenEdges(volume.triangles)
                                                    : std::vector<std::array<bool, 3>>{};
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (open[i][0] || open[i][1] || open[i][2]) {
      return name + " is a Z-fail volume that is not closed: an edge of its triangle " +
             std::to_string(i) + " is not matched by an edge running the other way";
    }
  }
  // Closed after clipping: the far plane must not cut a Z-fail volume, the near plane a
  // Z-pass one (a Z-fail volume is closed by its caps where the near plane cuts it).
  for (std::size_t i = 0; i < volume.triangles.size(); ++i) {
    for (const glm::vec4& v : volume.triangles[i].v) {
      if (volume.method == StencilMethod::ZFail && v.z > v.w) {
        return name + " is a Z-fail volume cut by the far plane (a vertex with z > w)" +
               triangle(i);
      }
      if (volume.method == StencilMethod::ZPass && v.z < -v.w) {
        return name + " is a Z-pass volume cut by the near plane (a vertex with z < -w)" +
               triangle(i);
      }
    }
  }
  // Inside the bounds: the window depth of every clipped piece.
  const TriangleSetup setup(width, height);
  std::vector<RasterTriangle> pieces;
  for (std::size_t i = 0; i < volume.triangles.size(); ++i) {
    pieces.clear();
    setup.append(volume.triangles[i], {false, false, false}, pieces);
    for (const RasterTriangle& p : pieces) {
      if (p.z_lo < volume.bounds->zmin || p.z_hi > volume.bounds->zmax) {
        return name + " reaches window depths [" + number(p.z_lo) + ", " + number(p.z_hi) +
               "], outside its bounds [" + number(volume.bounds->zmin) + ", " +
               number(volume.bounds->zmax) + "]" + triangle(i);
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> firstDepthBoundsViolation(const Frame& frame) {
  for (const ShadowVolume& v : frame.volumes) {
    if (auto why = depthBoundsViolation(v, frame.width, frame.height)) return why;
  }
  return std::nullopt;
}

}  // namespace hsvsim::golden
