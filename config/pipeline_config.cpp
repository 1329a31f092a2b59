#include "config/pipeline_config.h"

#include <map>
#include <vector>

#include "config/build_info.h"
#include "config/config_error.h"
#include "config/parameter_table.h"

namespace hsvsim::config {
namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw ConfigError(key + ": " + what);
}

// Whether `key` names a section: some parameter's key continues it.
bool isSection(const std::string& key) {
  const std::string prefix = key + ".";
  for (const Parameter& p : parameterTable()) {
    if (p.key.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

// The values read that their fields cannot hold (an enumeration's unknown name), by
// parameter: reported with the table's other problems, in its order.
using ReadProblems = std::map<const Parameter*, std::string>;

// Reads every parameter `object` names below `prefix` ("" at the top); unknown keys, keys
// that moved and sections that are not objects are errors naming the key.
void readSection(const Json& object, const std::string& prefix, PipelineConfig& c,
                 ReadProblems& read_problems) {
  for (const auto& [name, value] : object.items()) {
    std::string key = prefix;
    if (!key.empty()) key += '.';
    key += name;
    if (key == "dram.preset") continue;   // read first, by loadPipelineConfig
    if (key == kBuildStampKey) continue;  // config.json's stamp of the hsvsim that wrote it
    if (const Parameter* p = findParameter(key)) {
      if (auto problem = p->read(value, c)) read_problems[p] = std::move(*problem);
    } else if (const auto moved = movedParameter(key)) {
      fail(key, "moved to " + *moved);
    } else if (isSection(key)) {
      if (!value.is_object()) fail(key, "expected an object");
      readSection(value, key, c, read_problems);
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
  if (const auto values = dramPreset(c.memory.dram.name)) c.memory.dram = *values;
}

// Rules between keys; only asked once every key is in its own range, so that none divides
// by zero.
std::vector<std::string> crossKeyProblems(const PipelineConfig& c) {
  std::vector<std::string> problems = validate(c.memory.dram);
  std::uint64_t cache_bytes = 0;
  for (const CacheId id : kCacheIds) {
    const CacheConfig& cache = c.memory.caches[id];
    const auto p = validate(cache, "cache." + std::string(cacheName(id)));
    problems.insert(problems.end(), p.begin(), p.end());
    cache_bytes += cache.size_bytes;
  }
  if (cache_bytes > kMaxTotalCacheBytes) {
    problems.push_back("cache.*.size_bytes: the caches hold " + std::to_string(cache_bytes) +
                       " bytes in all, above " + std::to_string(kMaxTotalCacheBytes) +
                       " (each pipeline allocates its caches whole; docs/limits.md)");
  }
  if (c.stage1.clear_block_pixels < c.frame.tile_size) {
    problems.push_back(
        "stage1.clear_block_pixels: must hold whole tiles (at least frame.tile_size, " +
        std::to_string(c.frame.tile_size) + ")");
  } else if (c.stage1.shared_sample && c.stage1.clear_block_pixels < 2 * c.frame.tile_size) {
    problems.push_back(
        "stage1.shared_sample: needs a 2x2 group of tiles within a clear block (frame.tile_size " +
        std::to_string(c.frame.tile_size) + ", stage1.clear_block_pixels " +
        std::to_string(c.stage1.clear_block_pixels) + ")");
  }
  return problems;
}

[[noreturn]] void failAll(const std::vector<std::string>& problems) {
  std::string all;
  for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
  throw ConfigError(all);
}

}  // namespace

PipelineConfig loadPipelineConfig(const Json& document) {
  if (!document.is_object()) throw ConfigError("configuration: expected a JSON object");
  PipelineConfig c;
  readPreset(document, c);
  ReadProblems read_problems;
  readSection(document, "", c, read_problems);
  std::vector<std::string> problems;
  for (const Parameter& p : parameterTable()) {
    if (const auto read = read_problems.find(&p); read != read_problems.end()) {
      problems.push_back(read->second);
    } else if (auto problem = p.problem(c)) {
      problems.push_back(std::move(*problem));
    }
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
  if (auto problem = p->read(value, scratch)) throw ConfigError(*problem);
  if (auto problem = p->problem(scratch)) throw ConfigError(*problem);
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

}  // namespace hsvsim::config
