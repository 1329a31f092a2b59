#pragma once
// From world-space meshes, a camera and a light to a frame of the stream: every mesh is
// an occluder, each caster gets its shadow volume, with Z-fail or Z-pass chosen per volume
// (Z-pass only where the volume stays clear of the near plane) and depth bounds the golden
// model's depth-bounds test can trust.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "golden/frame.h"
#include "stimuli/gltf_model.h"
#include "stimuli/submission_order.h"

namespace hsvsim::stimuli {

enum class VolumeMethod { Automatic, ZFail, ZPass };

struct Camera {
  glm::vec3 eye{0.0f, 2.0f, 6.0f}, target{0.0f}, up{0.0f, 1.0f, 0.0f};
  float fovy_radians = 0.9f;
  float near = 0.1f;
  // 0: infinite far plane; a small epsilon (2.4e-7) nudges points at infinity just inside
  // it (Everitt and Kilgard 2002), for depth buffers that cannot hold exactly 1.
  float far_epsilon = 0.0f;
  // The view-projection with an infinite (or nudged-infinite) far plane.
  glm::mat4 viewProjection(float aspect) const;
};

struct SceneMesh {
  PosedMesh mesh;
  bool casts = true;
  VolumeMethod method = VolumeMethod::Automatic;  // used when the frame's is Automatic
  std::string origin = "a mesh";  // what the scene calls it, for errors: "objects[2] (...)"
};

struct ShadowOptions {
  VolumeMethod method = VolumeMethod::Automatic;  // Automatic: each mesh's own
  float light_range = 0.0f;
  SubmissionOrder order;
};

// `light_range` > 0 extrudes volumes of a point light to that distance instead of to
// infinity. Depth bounds follow the paper's Section 6: the caster's bounding box extended
// by the part of the view frustum inside the shadow volume of that box (the depth range
// of that box volume, clipped to the frustum), joined with the volume's own clipped range
// so that they are conservative to the last bit. Throws InputError naming the frame and the
// mesh's origin when a clip-space value is one no stream can carry (NaN, infinite, above
// kMaxStreamCoordinate), and naming the camera when its view is degenerate. The volumes
// and their triangles come in the options' submission order.
golden::Frame buildFrame(const std::vector<SceneMesh>& meshes, const Camera& camera,
                         const glm::vec4& light, std::uint32_t width, std::uint32_t height,
                         std::uint32_t index, const ShadowOptions& shadows = {});

}  // namespace hsvsim::stimuli
