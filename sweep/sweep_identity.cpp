#include "sweep/sweep_identity.h"

#include <filesystem>

#include "config/config_error.h"
#include "config/input_file.h"
#include "config/memory_config.h"
#include "config/pipeline_config.h"
#include "stimuli/gltf_source.h"
#include "stimuli/walkthrough.h"
#include "sweep/content_hash.h"

namespace hsvsim::sweep {
namespace {

using Json = nlohmann::json;

// A file's bytes read as `run` reads them: a regular file within the limit, else an
// InputError at once (a FIFO or /dev/zero would otherwise hang the sweep).
std::string hashOf(const std::string& path, std::uint64_t max_bytes) {
  return contentHash(config::readInputFile(path, max_bytes));
}

// A model's bytes and those of every external buffer it names, checked as a run checks
// them (stimuli/gltf_source.h).
Json modelHashes(const std::filesystem::path& model) {
  const stimuli::GltfSource source = stimuli::readGltfSource(model.string());
  Json out = Json::object();
  out[model.filename().string()] = contentHash(source.bytes);
  for (const std::string& file : source.buffer_files) {
    out[std::filesystem::path(file).lexically_relative(model.parent_path()).string()] =
        hashOf(file, stimuli::kMaxModelFileBytes);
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
  return {
      {"name", name}, {"description", hashOf(file, config::kMaxJsonFileBytes)}, {"models", models}};
}

Json configInputs(const Json& document) {
  try {
    return config::dumpPipelineConfig(config::loadPipelineConfig(document));
  } catch (const config::ConfigError& e) {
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
      {"algorithms", algorithms},
      {"bottleneck", p.bottleneck}};
  identity.id = contentHash(identity.inputs.dump()).substr(0, 16);
  return identity;
}

std::string executableHash() {
  return fileHash("/proc/self/exe");
}

}  // namespace hsvsim::sweep
