#pragma once
// The memory system's configuration: the dram.*, cache.* and memory_map.* keys of
// docs/configuration.md, read from JSON, overridden by key=value settings, validated with messages
// that name the key (docs/configuration.md).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tlm/cache.h"
#include "tlm/dram_config.h"

namespace hsvsim::mem {

struct MemoryConfig {
  static CacheConfig tileCache() {
    CacheConfig c;
    c.size_bytes = 16384;
    return c;
  }

  DramConfig dram = *dramPreset("ddr-2004");
  // By unit: the 2 kB PSV cache of the paper, and Z and stencil caches of 16 kB (our
  // assumption for the paper's era, docs/configuration.md).
  std::map<std::string, CacheConfig> caches = {
      {"psv", CacheConfig{}}, {"z", tileCache()}, {"stencil", tileCache()}};
  std::uint32_t psv_buffers = 4;
  std::uint64_t delay_stream_bytes = 1 << 20;
};

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the memory keys of a configuration document (other top-level sections are left
// to their owners). Throws ConfigError naming the key on unknown keys, wrong types and
// out-of-range values.
MemoryConfig loadMemoryConfig(const nlohmann::json& document);

// Applies "a.b.c=value" to a configuration document; the value is parsed as JSON when it
// can be (numbers, true, false), as a string otherwise. Throws ConfigError when malformed.
void applySetting(nlohmann::json& document, const std::string& setting);

}  // namespace hsvsim::mem
