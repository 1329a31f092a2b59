#include "tlm/memory_config.h"

#include "tlm/config_fields.h"

namespace hsvsim::mem {
namespace {

using Json = nlohmann::json;
using config::checkKeys;
using config::fail;
using config::readBool;
using config::readDouble;
using config::readUnsigned;

DramConfig readDram(const Json& j) {
  checkKeys(j, "dram",
            {"preset", "channels", "banks", "row_bytes", "bus_bits", "burst_length", "data_rate",
             "clock_mhz", "capacity_bytes", "t"});
  DramConfig c = *dramPreset("ddr-2004");
  if (const auto it = j.find("preset"); it != j.end()) {
    if (!it->is_string()) fail("dram.preset", "expected a string");
    const auto preset = dramPreset(it->get<std::string>());
    if (!preset) {
      std::string names;
      for (const auto& n : dramPresetNames()) names += (names.empty() ? "" : ", ") + n;
      fail("dram.preset", "unknown preset '" + it->get<std::string>() + "' (known: " + names + ")");
    }
    c = *preset;
  }
  readUnsigned(j, "dram", "channels", c.channels);
  readUnsigned(j, "dram", "banks", c.banks);
  readUnsigned(j, "dram", "row_bytes", c.row_bytes);
  readUnsigned(j, "dram", "bus_bits", c.bus_bits);
  readUnsigned(j, "dram", "burst_length", c.burst_length);
  readUnsigned(j, "dram", "data_rate", c.data_rate);
  readDouble(j, "dram", "clock_mhz", c.clock_mhz);
  readUnsigned(j, "dram", "capacity_bytes", c.capacity_bytes);
  if (const auto it = j.find("t"); it != j.end()) {
    checkKeys(
        *it, "dram.t",
        {"tRCD", "tCL", "tCWL", "tRP", "tRAS", "tWR", "tWTR", "tRRD", "tFAW", "tREFI", "tRFC"});
    DramTimings& t = c.t;
    readUnsigned(*it, "dram.t", "tRCD", t.tRCD);
    readUnsigned(*it, "dram.t", "tCL", t.tCL);
    readUnsigned(*it, "dram.t", "tCWL", t.tCWL);
    readUnsigned(*it, "dram.t", "tRP", t.tRP);
    readUnsigned(*it, "dram.t", "tRAS", t.tRAS);
    readUnsigned(*it, "dram.t", "tWR", t.tWR);
    readUnsigned(*it, "dram.t", "tWTR", t.tWTR);
    readUnsigned(*it, "dram.t", "tRRD", t.tRRD);
    readUnsigned(*it, "dram.t", "tFAW", t.tFAW);
    readUnsigned(*it, "dram.t", "tREFI", t.tREFI);
    readUnsigned(*it, "dram.t", "tRFC", t.tRFC);
  }
  return c;
}

CacheConfig readCache(const Json& j, const std::string& path, CacheConfig c) {
  checkKeys(j, path,
            {"size_bytes", "line_bytes", "ways", "hit_cycles", "clock_mhz", "write_back",
             "write_allocate"});
  readUnsigned(j, path, "size_bytes", c.size_bytes);
  readUnsigned(j, path, "line_bytes", c.line_bytes);
  readUnsigned(j, path, "ways", c.ways);
  readUnsigned(j, path, "hit_cycles", c.hit_cycles);
  readDouble(j, path, "clock_mhz", c.clock_mhz);
  readBool(j, path, "write_back", c.write_back);
  readBool(j, path, "write_allocate", c.write_allocate);
  return c;
}

}  // namespace

MemoryConfig loadMemoryConfig(const Json& document) {
  if (!document.is_object()) throw ConfigError("configuration: expected a JSON object");
  MemoryConfig config;
  if (const auto it = document.find("dram"); it != document.end()) config.dram = readDram(*it);
  if (const auto it = document.find("cache"); it != document.end()) {
    checkKeys(*it, "cache", {"psv", "z", "stencil"});
    for (const auto& [unit, value] : it->items()) {
      const auto existing = config.caches.find(unit);
      config.caches[unit] =
          readCache(value, "cache." + unit,
                    existing == config.caches.end() ? CacheConfig{} : existing->second);
    }
  }
  if (const auto it = document.find("memory_map"); it != document.end()) {
    checkKeys(*it, "memory_map", {"psv_buffers", "delay_stream_bytes"});
    readUnsigned(*it, "memory_map", "psv_buffers", config.psv_buffers);
    readUnsigned(*it, "memory_map", "delay_stream_bytes", config.delay_stream_bytes);
  }
  std::vector<std::string> problems = validate(config.dram);
  for (const auto& [unit, cache] : config.caches) {
    const auto p = validate(cache, "cache." + unit);
    problems.insert(problems.end(), p.begin(), p.end());
  }
  if (config.psv_buffers < 1 || config.psv_buffers > 1024) {
    problems.push_back("memory_map.psv_buffers: must be 1..1024");
  }
  if (config.delay_stream_bytes < 64 || config.delay_stream_bytes > (1ull << 32)) {
    problems.push_back("memory_map.delay_stream_bytes: must be 64 bytes .. 4 GiB");
  }
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
    throw ConfigError(all);
  }
  return config;
}

void applySetting(Json& document, const std::string& setting) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + setting + "': expected key=value");
  }
  const std::string key = setting.substr(0, eq), text = setting.substr(eq + 1);
  Json value = Json::parse(text, nullptr, false);
  if (value.is_discarded() || value.is_object() || value.is_array()) value = text;
  Json* node = &document;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError("--set '" + setting + "': empty key component");
    if (!node->is_object()) {
      if (!node->is_null()) throw ConfigError("--set " + key + ": " + part + " is not a section");
      *node = Json::object();
    }
    if (dot == std::string::npos) {
      (*node)[part] = value;
      return;
    }
    node = &(*node)[part];
    start = dot + 1;
  }
}

}  // namespace hsvsim::mem
