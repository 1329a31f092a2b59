#include "modules/pipeline_config.h"

#include <vector>

#include "modules/parameter_table.h"

namespace hsvsim::hw {
namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw mem::ConfigError(key + ": " + what);
}

// Whether `key` names a section: some parameter's key continues it.
bool isSection(const std::string& key) {
  const std::string prefix = key + ".";
  for (const Parameter& p : parameterTable()) {
    if (p.key.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

// Reads every parameter `object` names below `prefix` ("" at the top); unknown keys, keys
// that moved and sections that are not objects are errors naming the key.
void readSection(const Json& object, const std::string& prefix, PipelineConfig& c) {
  for (const auto& [name, value] : object.items()) {
    std::string key = prefix;
    if (!key.empty()) key += '.';
    key += name;
    if (key == "dram.preset") continue;  // read first, by loadPipelineConfig
    if (const Parameter* p = findParameter(key)) {
      p->read(value, c);
    } else if (const auto moved = movedParameter(key)) {
      fail(key, "moved to " + *moved);
    } else if (isSection(key)) {
      if (!value.is_object()) fail(key, "expected an object");
      readSection(value, key, c);
    } else {
      fail(prefix.empty() ? "configuration." + name : key, "unknown key");
    }
  }
}

// The preset, applied before any other dram.* key overrides one of its values.
void readPreset(const Json& document, PipelineConfig& c) {
  const auto dram = document.find("dram");
  if (dram == document.end() || !dram->is_object()) return;
  const auto preset = dram->find("preset");
  if (preset == dram->end()) return;
  findParameter("dram.preset")->read(*preset, c);
  if (const auto values = mem::dramPreset(c.memory.dram.name)) c.memory.dram = *values;
}

// Rules between keys; only asked once every key is in its own range, so that none divides
// by zero.
std::vector<std::string> crossKeyProblems(const PipelineConfig& c) {
  std::vector<std::string> problems = mem::validate(c.memory.dram);
  std::uint64_t cache_bytes = 0;
  for (const auto& [unit, cache] : c.memory.caches) {
    const auto p = mem::validate(cache, "cache." + unit);
    problems.insert(problems.end(), p.begin(), p.end());
    cache_bytes += cache.size_bytes;
  }
  if (cache_bytes > kMaxCacheBytes) {
    problems.push_back("cache.*.size_bytes: the caches hold " + std::to_string(cache_bytes) +
                       " bytes in all, above " + std::to_string(kMaxCacheBytes) +
                       " (each pipeline allocates its caches whole; docs/limits.md)");
  }
  if (c.clear_block_pixels < c.tile_size) {
    problems.push_back(
        "stage1.clear_block_pixels: must hold whole tiles (at least frame.tile_size, " +
        std::to_string(c.tile_size) + ")");
  } else if (c.shared_sample && c.clear_block_pixels < 2 * c.tile_size) {
    problems.push_back(
        "stage1.shared_sample: needs a 2x2 group of tiles within a clear block (frame.tile_size " +
        std::to_string(c.tile_size) + ", stage1.clear_block_pixels " +
        std::to_string(c.clear_block_pixels) + ")");
  }
  return problems;
}

[[noreturn]] void failAll(const std::vector<std::string>& problems) {
  std::string all;
  for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
  throw mem::ConfigError(all);
}

}  // namespace

PipelineConfig loadPipelineConfig(const Json& document) {
  if (!document.is_object()) throw mem::ConfigError("configuration: expected a JSON object");
  PipelineConfig c;
  readPreset(document, c);
  readSection(document, "", c);
  std::vector<std::string> problems;
  for (const Parameter& p : parameterTable()) {
    if (auto problem = p.problem(c)) problems.push_back(std::move(*problem));
  }
  if (!problems.empty()) failAll(problems);
  problems = crossKeyProblems(c);
  if (!problems.empty()) failAll(problems);
  return c;
}

void checkParameterValue(const std::string& key, const Json& value) {
  const Parameter* p = findParameter(key);
  if (!p) {
    if (const auto moved = movedParameter(key)) fail(key, "moved to " + *moved);
    fail(key, "unknown key");
  }
  PipelineConfig scratch;
  p->read(value, scratch);
  if (auto problem = p->problem(scratch)) throw mem::ConfigError(*problem);
}

Json dumpPipelineConfig(const PipelineConfig& c) {
  Json out = Json::object();
  for (const Parameter& p : parameterTable()) {
    std::string pointer = "/" + p.key;
    for (char& ch : pointer) ch = ch == '.' ? '/' : ch;
    out[Json::json_pointer(pointer)] = p.value(c);
  }
  return out;
}

}  // namespace hsvsim::hw
