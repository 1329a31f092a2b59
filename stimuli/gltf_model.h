#pragma once
// A glTF 2.0 model (.gltf or .glb) reduced to what shadows need: triangle geometry. The
// node hierarchy with its transforms is applied, skinned meshes are posed by an animation
// at a given time, TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitives are turned into
// triangles, and textures are never decoded (missing ones give one warning, except for the
// models hsvsim ships, whose PROVENANCE.md says their textures were left out). Corrupt,
// truncated or hostile files throw GltfError naming the file.

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <string>
#include <vector>
#include "config/input_error.h"

#include <glm/vec3.hpp>

namespace tinygltf {
class Model;
}

namespace hsvsim::stimuli {

class GltfError : public config::InputError {
 public:
  using config::InputError::InputError;
};

// One mesh instance in the model's space (the root of the glTF scene).
struct PosedMesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

class GltfModel {
 public:
  static GltfModel load(const std::string& path);
  ~GltfModel();
  GltfModel(GltfModel&&) noexcept;
  GltfModel& operator=(GltfModel&&) noexcept;

  // The meshes of the default scene, skinned ones posed by `animation` at `time` seconds
  // (clamped to the animation's range; no animation: the bind pose).
  std::vector<PosedMesh> pose(double time = 0.0, int animation = 0) const;

  int animationCount() const;
  double animationDuration(int animation) const;
  // Load warnings, one line each (missing textures are folded into one).
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::string& path() const { return path_; }

 private:
  GltfModel() = default;
  std::string path_;
  std::unique_ptr<tinygltf::Model> model_;
  std::vector<std::string> warnings_;
};

}  // namespace hsvsim::stimuli
