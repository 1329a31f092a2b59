#pragma once
// A scene description turned into frames: models loaded once, posed by their animation at
// each frame's time, placed, joined by procedural objects, seen along the camera path and
// lit along the light path (both interpolated linearly between keyframes, held at the
// ends). The same scene and frame give a byte-identical stream.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "golden/frame.h"
#include "stimuli/gltf_model.h"
#include "stimuli/scene_description.h"

namespace hsvsim::stimuli {

class Walkthrough {
 public:
  explicit Walkthrough(SceneDescription scene);

  const SceneDescription& scene() const { return scene_; }
  std::uint32_t frameCount() const { return scene_.frames; }
  // The world-space meshes of frame `index`, each with whether it casts.
  std::vector<SceneMesh> meshes(std::uint32_t index) const;
  Camera camera(std::uint32_t index) const;
  glm::vec4 light(std::uint32_t index) const;
  golden::Frame frame(std::uint32_t index) const;
  // Warnings of loading the models (missing textures and the like), once each.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  double time(std::uint32_t index) const { return index * scene_.frame_time; }
  // Throws SceneError when the objects, models posed, pass kMaxSceneTriangles.
  void checkTriangleBudget() const;

  SceneDescription scene_;
  std::map<std::string, std::shared_ptr<GltfModel>> models_;
  std::vector<std::vector<PosedMesh>> procedural_;  // by object, empty for models
  std::vector<std::string> warnings_;
};

// The built-in scenes by name (simple, knights, amphitheater, powerplant, sponza, bunny and
// one per model), found in the repository's stimuli/scenes.
std::vector<std::string> builtInSceneNames();
// A scene file path, or a built-in name, to its description.
SceneDescription resolveScene(const std::string& file_or_name);
// The file resolveScene reads; throws SceneError when there is none.
std::string sceneFilePath(const std::string& file_or_name);

}  // namespace hsvsim::stimuli
