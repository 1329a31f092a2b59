#include "stimuli/frame_builder.h"

#include <cmath>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "config/input_error.h"
#include "stimuli/box_mesh.h"
#include "stimuli/mesh_shadow_volume.h"
#include "stimuli/shadow_volume_builder.h"
#include "stimuli/stream_record.h"

namespace hsvsim::stimuli {
namespace {

std::vector<golden::ClipTriangle> toClip(const glm::mat4& vp,
                                         const std::vector<std::array<glm::vec4, 3>>& world) {
  std::vector<golden::ClipTriangle> out;
  out.reserve(world.size());
  for (const auto& t : world) out.push_back({{vp * t[0], vp * t[1], vp * t[2]}});
  return out;
}

bool storable(const glm::vec4& v) {
  return isStorableCoordinate(v.x) && isStorableCoordinate(v.y) && isStorableCoordinate(v.z) &&
         isStorableCoordinate(v.w);
}

// The clip-space triangles of `mesh` as the stream will carry them, checked first.
void requireStorable(const std::vector<golden::ClipTriangle>& triangles, const SceneMesh& mesh,
                     std::uint32_t frame, const char* what) {
  for (const auto& t : triangles) {
    for (const glm::vec4& v : t.v) {
      if (!storable(v)) {
        throw config::InputError(
            mesh.origin + ": frame " + std::to_string(frame) + ": its " + what +
            " reach clip-space coordinates no stream can hold (NaN, infinite or "
            "of magnitude above 1e18): the object is too large or too far away");
      }
    }
  }
}

// The corners of the mesh's axis-aligned bounding box.
std::pair<glm::vec3, glm::vec3> boundsOf(const PosedMesh& m) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return {lo, hi};
}

// The caster's axis-aligned bounding box as a closed mesh.
PosedMesh boundingBox(const PosedMesh& m) {
  const auto [lo, hi] = boundsOf(m);
  PosedMesh box;
  appendBox(box, lo, hi);
  return box;
}

// From the eye to the centre of the mesh's bounding box.
float distanceToCentre(const PosedMesh& m, const glm::vec3& eye) {
  const auto [lo, hi] = boundsOf(m);
  return glm::length(0.5f * (lo + hi) - eye);
}

}  // namespace

glm::mat4 Camera::viewProjection(float aspect) const {
  const float f = 1.0f / std::tan(0.5f * fovy_radians);
  glm::mat4 p(0.0f);
  p[0][0] = f / aspect;
  p[1][1] = f;
  p[2][2] = far_epsilon - 1.0f;
  p[2][3] = -1.0f;
  p[3][2] = (far_epsilon - 2.0f) * near;
  return p * glm::lookAt(eye, target, up);
}

golden::Frame buildFrame(const std::vector<SceneMesh>& meshes, const Camera& camera,
                         const glm::vec4& light, std::uint32_t width, std::uint32_t height,
                         std::uint32_t index, const ShadowOptions& shadows) {
  const float light_range = shadows.light_range;
  const SideOrder side_order = shadows.order.triangles == TriangleOrder::SilhouetteLoop
                                   ? SideOrder::SilhouetteLoop
                                   : SideOrder::ByEdge;
  golden::Frame frame;
  frame.index = index;
  frame.width = width;
  frame.height = height;
  frame.light = light;
  const glm::mat4 vp =
      camera.viewProjection(static_cast<float>(width) / static_cast<float>(height));
  frame.view_projection = vp;
  for (int i = 0; i < 16; ++i) {
    if (!isStorableCoordinate(vp[i / 4][i % 4])) {
      throw config::InputError(
          "frame " + std::to_string(index) +
          ": camera: the view is degenerate (up parallel to the view direction)");
    }
  }
  for (const SceneMesh& m : meshes) {
    const std::size_t first = frame.occluders.size();
    for (const auto& t : m.mesh.triangles) {
      frame.occluders.push_back({{vp * glm::vec4(m.mesh.positions[t[0]], 1.0f),
                                  vp * glm::vec4(m.mesh.positions[t[1]], 1.0f),
                                  vp * glm::vec4(m.mesh.positions[t[2]], 1.0f)}});
    }
    requireStorable(
        {frame.occluders.begin() + static_cast<std::ptrdiff_t>(first), frame.occluders.end()}, m,
        index, "triangles");
  }
  std::vector<float> caster_distance;
  for (const SceneMesh& m : meshes) {
    if (!m.casts) continue;
    // Decide on the capped volume, which bounds the uncapped one.
    std::vector<golden::ClipTriangle> capped =
        toClip(vp, meshShadowVolume(m.mesh, light, true, light_range, side_order).triangles);
    if (capped.empty()) continue;
    const VolumeMethod chosen =
        shadows.method == VolumeMethod::Automatic ? m.method : shadows.method;
    const bool zpass = chosen == VolumeMethod::ZPass ||
                       (chosen == VolumeMethod::Automatic && clearOfNearPlane(capped));
    golden::ShadowVolume v;
    v.id = static_cast<std::uint32_t>(frame.volumes.size());
    v.method = zpass ? golden::StencilMethod::ZPass : golden::StencilMethod::ZFail;
    v.triangles =
        zpass
            ? toClip(vp, meshShadowVolume(m.mesh, light, false, light_range, side_order).triangles)
            : std::move(capped);
    if (shadows.order.triangles == TriangleOrder::Morton) sortByScreenMorton(v.triangles);
    requireStorable(v.triangles, m, index, "shadow-volume triangles");
    const golden::DepthBounds own = clippedDepthRange(v.triangles, width, height);
    const golden::DepthBounds box = clippedDepthRange(
        toClip(vp, meshShadowVolume(boundingBox(m.mesh), light, true, light_range).triangles),
        width, height);
    v.bounds = golden::DepthBounds{std::min(own.zmin, box.zmin), std::max(own.zmax, box.zmax)};
    frame.volumes.push_back(std::move(v));
    caster_distance.push_back(distanceToCentre(m.mesh, camera.eye));
  }
  orderVolumes(frame, caster_distance, shadows.order.volumes, shadows.order.seed);
  return frame;
}

}  // namespace hsvsim::stimuli
