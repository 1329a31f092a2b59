// The units' configuration: defaults model the paper's setup (docs/configuration.md), every key can
// be set, and unknown keys, wrong types and out-of-range values are errors naming the key.

#include <gtest/gtest.h>

#include "modules/pipeline_config.h"

namespace hsvsim::hw {
namespace {

using nlohmann::json;

TEST(PipelineConfig, DefaultsModelThePaper) {
  const PipelineConfig c = loadPipelineConfig(json::object());
  EXPECT_EQ(c.tile_size, 8u);
  EXPECT_EQ(c.memory.caches.at("psv").size_bytes, 2048u);
  EXPECT_EQ(c.memory.delay_stream_bytes, 1u << 20);
  EXPECT_DOUBLE_EQ(c.z_compression, 0.5);
  EXPECT_EQ(c.smin_smax_bits, 8u);
  EXPECT_EQ(c.memory.caches.at("z").size_bytes, 16384u);
  EXPECT_EQ(c.memory.caches.at("stencil").size_bytes, 16384u);
  EXPECT_EQ(c.memory.dram.name, "ddr-2004");
}

TEST(PipelineConfig, EveryUnitKeyIsRead) {
  json d;
  mem::applySetting(d, "pipeline.clock_mhz=500");
  mem::applySetting(d, "pipeline.fifo_depth=4");
  mem::applySetting(d, "pipeline.quantum_ns=250");
  mem::applySetting(d, "pipeline.watchdog_us=10");
  mem::applySetting(d, "setup.cycles_per_triangle=2");
  mem::applySetting(d, "z.pixels_per_clock=16");
  mem::applySetting(d, "z.compression=0.25");
  mem::applySetting(d, "stage1.tile_size=16");
  mem::applySetting(d, "stage1.tiles_per_clock=2");
  mem::applySetting(d, "stage2.tiles_per_clock=4");
  mem::applySetting(d, "stage2.pixels_per_clock=32");
  mem::applySetting(d, "stage2.smin_smax_bits=1");
  mem::applySetting(d, "lighting.tiles_per_clock=2");
  mem::applySetting(d, "lighting.pixels_per_clock=4");
  mem::applySetting(d, "cache.z.ways=8");
  mem::applySetting(d, "stage1.shared_sample=true");
  const PipelineConfig c = loadPipelineConfig(d);
  EXPECT_DOUBLE_EQ(c.clock_mhz, 500);
  EXPECT_EQ(c.fifo_depth, 4u);
  EXPECT_DOUBLE_EQ(c.quantum_ns, 250);
  EXPECT_DOUBLE_EQ(c.watchdog_us, 10);
  EXPECT_EQ(c.setup_cycles_per_triangle, 2u);
  EXPECT_EQ(c.z_pixels_per_clock, 16u);
  EXPECT_DOUBLE_EQ(c.z_compression, 0.25);
  EXPECT_EQ(c.tile_size, 16u);
  EXPECT_EQ(c.stage1_tiles_per_clock, 2u);
  EXPECT_TRUE(c.shared_sample);
  EXPECT_EQ(c.stage2_tiles_per_clock, 4u);
  EXPECT_EQ(c.stage2_pixels_per_clock, 32u);
  EXPECT_EQ(c.smin_smax_bits, 1u);
  EXPECT_EQ(c.lighting_tiles_per_clock, 2u);
  EXPECT_EQ(c.lighting_pixels_per_clock, 4u);
  // A partial cache section overrides its own defaults only.
  EXPECT_EQ(c.memory.caches.at("z").ways, 8u);
  EXPECT_EQ(c.memory.caches.at("z").size_bytes, 16384u);
}

TEST(PipelineConfig, ErrorsNameTheKey) {
  const struct {
    const char* setting;
    const char* message;
  } cases[] = {
      {"stage1.tile_size=12", "stage1.tile_size: must be 4, 8, 16 or 32"},
      {"stage2.smin_smax_bits=4", "stage2.smin_smax_bits: must be 8 or 1"},
      {"stage2.pixels_per_clock=0", "stage2.pixels_per_clock: must be 1..4096"},
      {"cache.z.ways=0", "cache.z.ways: must be 1..64"},
      {"cache.psv.line_bytes=0", "cache.psv.line_bytes: must be a power of two in 4..4096"},
      {"cache.stencil.size_bytes=134217728", "cache.stencil.size_bytes: must be at most 64 MiB"},
      {"cache.psv.hit_cycles=100000", "cache.psv.hit_cycles: must be 0..1000"},
      {"cache.z.clock_mhz=1e-9", "cache.z.clock_mhz: must be in [1, 10000]"},
      {"pipeline.watchdog_us=1e-7", "pipeline.watchdog_us: must be in [1, 1e9]"},
      {"pipeline.requests_in_flight=0", "pipeline.requests_in_flight: must be 1..1024"},
      {"pipeline.quantum_ns=1e-30", "pipeline.quantum_ns: must be in [1, 1e9]"},
      {"pipeline.clock_mhz=1e-12", "pipeline.clock_mhz: must be in [1, 100000]"},
      {"dram.clock_mhz=1e-300", "dram.clock_mhz: must be in [1, 10000]"},
      // Found by config_fuzz: each a division by zero in the validation itself.
      {"dram.data_rate=0", "dram.data_rate: must be 1, 2, 4 or 8"},
      {"dram.row_bytes=0", "dram.row_bytes: must be a power of two"},
      {"dram.channels=0", "dram.channels: must be 1..64"},
      {"dram.banks=0", "dram.banks: must be a power of two up to 64"},
      {"dram.t.tRCD=4000000000", "dram.t: every timing but tREFI must be at most 10000 cycles"},
      {"z.compression=1", "z.compression: must be in [0, 1)"},
      {"z.compression=lots", "z.compression: expected a number"},
      {"pipeline.fifo_depth=-1", "pipeline.fifo_depth: expected an unsigned integer"},
      {"pipeline.speed=1", "pipeline.speed: unknown key"},
      {"stage9.x=1", "configuration.stage9: unknown key"},
      {"memory_map.psv_buffers=0", "memory_map.psv_buffers: must be 1..1024"},
      {"stage1.shared_sample=1", "stage1.shared_sample: expected true or false"},
  };
  json big_tiles;
  mem::applySetting(big_tiles, "stage1.tile_size=32");
  mem::applySetting(big_tiles, "stage1.shared_sample=true");
  EXPECT_THROW(
      {
        try {
          loadPipelineConfig(big_tiles);
        } catch (const mem::ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("stage1.shared_sample: needs a tile size of 16"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      mem::ConfigError);
  for (const auto& c : cases) {
    json d;
    mem::applySetting(d, c.setting);
    try {
      loadPipelineConfig(d);
      ADD_FAILURE() << c.setting << " was accepted";
    } catch (const mem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.setting << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace hsvsim::hw
