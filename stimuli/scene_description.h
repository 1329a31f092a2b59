#pragma once
// Scene descriptions (docs/scene-format.md): glTF models placed by transforms and
// procedural objects, camera and light paths, frame count, resolution and shadow options.
// Parsing rejects unknown keys and bad values with errors that name the key.

#include <cstdint>
#include <optional>
#include <stdexcept>

#include <string>
#include <vector>
#include "config/input_error.h"

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "stimuli/frame_builder.h"

namespace hsvsim::stimuli {

// The most boxes one object may hold: 100,000 take 0.6 GB and 5 s a frame in the golden
// model, 1,000,000 took 5.8 GB (docs/limits.md).
inline constexpr int kMaxBoxes = 100000;
// The most groups along each side of a boxes object's area (`boxes.group`).
inline constexpr int kMaxBoxGroups = 256;
// What a whole scene may hold, summed over its objects and checked before any geometry is
// built: within every key's own limit, several large objects together took 1.4 to 1.6 GB for
// a 64x48 frame (docs/limits.md, "Scenes").
inline constexpr int kMaxSceneObjects = 10000;
inline constexpr std::uint64_t kMaxSceneTriangles = 1000000;  // procedural and models
inline constexpr std::uint64_t kMaxSceneVolumes = 100000;     // shadow volumes a frame

class SceneError : public config::InputError {
 public:
  using config::InputError::InputError;
};

struct CameraKey {
  double time = 0.0;
  glm::vec3 eye{0.0f, 2.0f, 6.0f}, target{0.0f}, up{0.0f, 1.0f, 0.0f};
};

struct LightKey {
  double time = 0.0;
  glm::vec3 value{0.0f, 10.0f, 0.0f};  // position (point) or direction towards the light
};

enum class ProceduralKind { None, Floor, Tiers, Boxes };

struct SceneObject {
  std::string model;  // path relative to the scene file's directory; empty for procedural
  ProceduralKind procedural = ProceduralKind::None;
  // Procedural parameters (see docs/scene-format.md for each kind).
  float size = 10.0f;
  int cells = 8;
  int rings = 4, segments = 24;
  float inner_radius = 4.0f, step_height = 0.4f, step_depth = 0.8f;
  bool solid = false;  // tiers as one welded stepped solid instead of a box per seat
  int count = 100;
  std::uint64_t seed = 1;
  float min_height = 0.5f, max_height = 3.0f;
  float min_width = 0.1f, max_width = 0.6f;  // boxes: each side of the footprint
  int group = 0;  // boxes: group x group volumes over the area; 0: one volume per box
  // Placement
  glm::vec3 position{0.0f};
  float rotate_y_degrees = 0.0f;
  float scale = 1.0f;
  bool normalize = false;  // scale the model to unit height, standing on y = 0
  int split = 1;           // cast split x split volumes, one per xz cell of the mesh
  // Animation
  int animation = 0;
  double time_offset = 0.0;
  bool casts = true;
  VolumeMethod method = VolumeMethod::Automatic;  // when the scene's is automatic
};

struct SceneDescription {
  std::string name;
  std::string directory;  // for model paths
  std::uint32_t width = 1280, height = 1024;
  std::uint32_t frames = 8;
  double frame_time = 0.1;  // seconds of scene time between frames
  float fovy_degrees = 50.0f;
  float near = 0.1f;
  bool nudged_far = false;
  std::vector<CameraKey> camera_path;
  bool directional_light = false;
  float light_range = 0.0f;  // attenuation range of a point light; 0: extrude to infinity
  std::vector<LightKey> light_path;
  VolumeMethod method = VolumeMethod::Automatic;
  SubmissionOrder order;  // shadows.volume_order, shadows.triangle_order, shadows.order_seed
  std::vector<SceneObject> objects;
};

// The triangles a procedural object is built of, from its parameters alone (an upper bound
// for solid tiers); 0 for a model, whose triangles are known once it is loaded.
std::uint64_t proceduralTriangles(const SceneObject& object);

// `where` names the source in messages (a file name).
SceneDescription parseSceneDescription(const nlohmann::json& document, const std::string& where,
                                       const std::string& directory);
SceneDescription loadSceneDescription(const std::string& path);

}  // namespace hsvsim::stimuli
