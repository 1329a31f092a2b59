#include "testbench/sweep_identity.h"

#include <filesystem>

#include "modules/pipeline_config.h"
#include "stimuli/json_document.h"
#include "stimuli/walkthrough.h"
#include "testbench/content_hash.h"
#include "tlm/memory_config.h"

namespace hsvsim::testbench {
namespace {

using Json = nlohmann::json;

std::string hashOf(const std::string& path) {
  try {
    return fileHash(path);
  } catch (const std::runtime_error& e) {
    throw stimuli::InputError(e.what());
  }
}

// A model's bytes and, for a .gltf, those of every external buffer it names.
Json modelHashes(const std::filesystem::path& model) {
  Json out = Json::object();
  out[model.filename().string()] = hashOf(model.string());
  if (model.extension() != ".gltf") return out;
  const Json gltf = stimuli::loadJsonFile(model.string());
  if (!gltf.contains("buffers") || !gltf["buffers"].is_array()) return out;
  for (const Json& b : gltf["buffers"]) {
    if (!b.contains("uri") || !b["uri"].is_string()) continue;
    const std::string uri = b["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) continue;
    out[uri] = hashOf((model.parent_path() / uri).string());
  }
  return out;
}

// The scene by its name as the spec writes it (a file's path depends on how the spec was
// named) and by the bytes of its description and models.
Json sceneInputs(const std::string& name, const std::string& scene) {
  const std::string file = stimuli::sceneFilePath(scene);
  const stimuli::SceneDescription s = stimuli::loadSceneDescription(file);
  Json models = Json::object();
  for (const stimuli::SceneObject& o : s.objects) {
    if (o.model.empty() || models.contains(o.model)) continue;
    models[o.model] = modelHashes(std::filesystem::path(s.directory) / o.model);
  }
  return {{"name", name}, {"description", hashOf(file)}, {"models", models}};
}

Json configInputs(const Json& document) {
  try {
    return hw::dumpPipelineConfig(hw::loadPipelineConfig(document));
  } catch (const mem::ConfigError& e) {
    return {{"unresolved", document}};
  }
}

}  // namespace

PointIdentity PointIdentifier::identify(const SweepPoint& p) {
  const std::string name = p.axis_values.front().second.get<std::string>();
  auto scene = scenes_.find(name);
  if (scene == scenes_.end()) scene = scenes_.emplace(name, sceneInputs(name, p.input.scene)).first;
  PointIdentity identity;
  Json algorithms = Json::array();
  for (golden::Algorithm a : p.algorithms)
    algorithms.push_back(std::string(golden::algorithmKey(a)));
  identity.inputs = {
      {"hsvsim", build_hash_},
      {"config", configInputs(p.config_document)},
      {"scene", scene->second},
      {"frames", p.input.has_frames ? Json(std::to_string(p.input.frames.first) + ".." +
                                           std::to_string(p.input.frames.last))
                                    : Json()},
      {"resolution",
       p.input.width ? Json(std::to_string(p.input.width) + "x" + std::to_string(p.input.height))
                     : Json()},
      {"volume_order",
       p.input.volume_order ? Json(stimuli::volumeOrderName(*p.input.volume_order)) : Json()},
      {"triangle_order",
       p.input.triangle_order ? Json(stimuli::triangleOrderName(*p.input.triangle_order)) : Json()},
      {"algorithms", algorithms}};
  identity.id = contentHash(identity.inputs.dump()).substr(0, 16);
  return identity;
}

std::string executableHash() {
  return fileHash("/proc/self/exe");
}

}  // namespace hsvsim::testbench
