#pragma once
// The memory system's configuration: the values of the dram.*, cache.* and memory_map.*
// keys of docs/configuration.md (read and checked by the parameter table).

#include <cstdint>

#include "config/cache_config.h"
#include "config/dram_config.h"

namespace hsvsim::config {

struct MemoryConfig {
  // The Z and stencil caches feed Stage 2's per-pixel work: 16 misses and write-backs in
  // flight cover the DRAM's bandwidth-latency product (docs/hardware.md, "Timing").
  static CacheConfig tileCache() {
    CacheConfig c;
    c.size_bytes = 16384;
    c.mshrs = 16;
    c.write_buffer = 16;
    return c;
  }

  DramConfig dram = *dramPreset("ddr-2004");
  // By unit: the 2 kB PSV cache of the paper, and Z and stencil caches of 16 kB (our
  // assumption for the paper's era, docs/configuration.md).
  CacheConfigs caches{CacheConfig{}, tileCache(), tileCache()};
  std::uint32_t psv_buffers = 4;
  std::uint64_t delay_stream_bytes = 1 << 20;
};

}  // namespace hsvsim::config
