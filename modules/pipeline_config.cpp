#include "modules/pipeline_config.h"

#include <vector>

#include "golden/tile_grid.h"
#include "tlm/config_fields.h"

namespace hsvsim::hw {
namespace {

using mem::config::checkKeys;
using mem::config::readBool;
using mem::config::readDouble;
using mem::config::readUnsigned;
using Json = nlohmann::json;

const Json* section(const Json& document, const char* name) {
  const auto it = document.find(name);
  return it == document.end() ? nullptr : &*it;
}

void require(std::vector<std::string>& problems, bool ok, const std::string& message) {
  if (!ok) problems.push_back(message);
}

}  // namespace

PipelineConfig loadPipelineConfig(const Json& document) {
  if (!document.is_object()) throw mem::ConfigError("configuration: expected a JSON object");
  checkKeys(
      document, "configuration",
      {"dram", "cache", "memory_map", "pipeline", "setup", "z", "stage1", "stage2", "lighting"});
  PipelineConfig c;
  c.memory = mem::loadMemoryConfig(document);
  if (const Json* s = section(document, "pipeline")) {
    checkKeys(*s, "pipeline",
              {"clock_mhz", "fifo_depth", "quantum_ns", "watchdog_us", "requests_in_flight"});
    readDouble(*s, "pipeline", "clock_mhz", c.clock_mhz);
    readUnsigned(*s, "pipeline", "fifo_depth", c.fifo_depth);
    readDouble(*s, "pipeline", "quantum_ns", c.quantum_ns);
    readDouble(*s, "pipeline", "watchdog_us", c.watchdog_us);
    readUnsigned(*s, "pipeline", "requests_in_flight", c.requests_in_flight);
  }
  if (const Json* s = section(document, "setup")) {
    checkKeys(*s, "setup", {"cycles_per_triangle"});
    readUnsigned(*s, "setup", "cycles_per_triangle", c.setup_cycles_per_triangle);
  }
  if (const Json* s = section(document, "z")) {
    checkKeys(*s, "z", {"pixels_per_clock", "compression"});
    readUnsigned(*s, "z", "pixels_per_clock", c.z_pixels_per_clock);
    readDouble(*s, "z", "compression", c.z_compression);
  }
  if (const Json* s = section(document, "stage1")) {
    checkKeys(*s, "stage1", {"tile_size", "tiles_per_clock", "shared_sample"});
    readUnsigned(*s, "stage1", "tile_size", c.tile_size);
    readUnsigned(*s, "stage1", "tiles_per_clock", c.stage1_tiles_per_clock);
    readBool(*s, "stage1", "shared_sample", c.shared_sample);
  }
  if (const Json* s = section(document, "stage2")) {
    checkKeys(*s, "stage2", {"tiles_per_clock", "pixels_per_clock", "smin_smax_bits"});
    readUnsigned(*s, "stage2", "tiles_per_clock", c.stage2_tiles_per_clock);
    readUnsigned(*s, "stage2", "pixels_per_clock", c.stage2_pixels_per_clock);
    readUnsigned(*s, "stage2", "smin_smax_bits", c.smin_smax_bits);
  }
  if (const Json* s = section(document, "lighting")) {
    checkKeys(*s, "lighting", {"tiles_per_clock", "pixels_per_clock"});
    readUnsigned(*s, "lighting", "tiles_per_clock", c.lighting_tiles_per_clock);
    readUnsigned(*s, "lighting", "pixels_per_clock", c.lighting_pixels_per_clock);
  }

  std::vector<std::string> problems;
  // Every time and rate has a range that keeps a run finite: a clock of 1e-12 MHz or a
  // watchdog window of 1e-7 us would take longer than any run can (docs/limits.md).
  require(problems, c.clock_mhz >= 1 && c.clock_mhz <= 100000,
          "pipeline.clock_mhz: must be in [1, 100000]");
  require(problems, c.fifo_depth >= 1 && c.fifo_depth <= 65536,
          "pipeline.fifo_depth: must be 1..65536");
  require(problems, c.quantum_ns >= 1 && c.quantum_ns <= 1e9,
          "pipeline.quantum_ns: must be in [1, 1e9]");
  require(problems, c.watchdog_us >= 1 && c.watchdog_us <= 1e9,
          "pipeline.watchdog_us: must be in [1, 1e9]");
  require(problems, c.requests_in_flight >= 1 && c.requests_in_flight <= 1024,
          "pipeline.requests_in_flight: must be 1..1024");
  require(problems, c.setup_cycles_per_triangle >= 1 && c.setup_cycles_per_triangle <= 100000,
          "setup.cycles_per_triangle: must be 1..100000");
  require(problems, c.z_pixels_per_clock >= 1 && c.z_pixels_per_clock <= 4096,
          "z.pixels_per_clock: must be 1..4096");
  require(problems, c.z_compression >= 0 && c.z_compression < 1,
          "z.compression: must be in [0, 1)");
  require(problems, golden::isSupportedTileSize(c.tile_size),
          "stage1.tile_size: must be 4, 8, 16 or 32");
  require(problems, c.stage1_tiles_per_clock >= 1 && c.stage1_tiles_per_clock <= 4096,
          "stage1.tiles_per_clock: must be 1..4096");
  require(problems, !c.shared_sample || c.tile_size <= 16,
          "stage1.shared_sample: needs a tile size of 16 or less (a 2x2 group within a 32x32 "
          "clear block)");
  require(problems, c.stage2_tiles_per_clock >= 1 && c.stage2_tiles_per_clock <= 4096,
          "stage2.tiles_per_clock: must be 1..4096");
  require(problems, c.stage2_pixels_per_clock >= 1 && c.stage2_pixels_per_clock <= 4096,
          "stage2.pixels_per_clock: must be 1..4096");
  require(problems, c.smin_smax_bits == 8 || c.smin_smax_bits == 1,
          "stage2.smin_smax_bits: must be 8 or 1");
  require(problems, c.lighting_tiles_per_clock >= 1 && c.lighting_tiles_per_clock <= 4096,
          "lighting.tiles_per_clock: must be 1..4096");
  require(problems, c.lighting_pixels_per_clock >= 1 && c.lighting_pixels_per_clock <= 4096,
          "lighting.pixels_per_clock: must be 1..4096");
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
    throw mem::ConfigError(all);
  }
  return c;
}

}  // namespace hsvsim::hw
