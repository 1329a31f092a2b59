// The configuration, read by the parameter table: defaults model the paper's setup
// (docs/configuration.md), every key can be set, the DRAM preset comes first, unknown keys,
// moved keys, wrong types and out-of-range values are errors naming the key, and the dump
// reads back to the same configuration; every setting the README and docs/ show is one the
// table accepts.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "config/config_error.h"
#include "config/dotted_key.h"
#include "config/parameter_table.h"
#include "config/pipeline_config.h"

namespace hsvsim::config {
namespace {

using nlohmann::json;

TEST(PipelineConfig, DefaultsModelThePaper) {
  const PipelineConfig c = loadPipelineConfig(json::object());
  EXPECT_EQ(c.frame.tile_size, 8u);
  EXPECT_EQ(c.memory.caches.psv.size_bytes, 2048u);
  EXPECT_EQ(c.memory.delay_stream_bytes, 1u << 20);
  EXPECT_DOUBLE_EQ(c.z.compression, 0.5);
  EXPECT_EQ(c.stage2.smin_smax_bits, 8u);
  EXPECT_EQ(c.memory.caches.z.size_bytes, 16384u);
  EXPECT_EQ(c.memory.caches.stencil.size_bytes, 16384u);
  EXPECT_EQ(c.memory.dram.name, "ddr-2004");
}

TEST(PipelineConfig, EveryUnitKeyIsRead) {
  json d;
  applySetting(d, "pipeline.clock_mhz=500");
  applySetting(d, "pipeline.fifo_depth=4");
  applySetting(d, "pipeline.quantum_ns=250");
  applySetting(d, "pipeline.watchdog_us=10");
  applySetting(d, "setup.cycles_per_triangle=2");
  applySetting(d, "z.pixels_per_clock=16");
  applySetting(d, "z.compression=0.25");
  applySetting(d, "frame.tile_size=16");
  applySetting(d, "stage1.tiles_per_clock=2");
  applySetting(d, "stage2.tiles_per_clock=4");
  applySetting(d, "stage2.pixels_per_clock=32");
  applySetting(d, "stage2.smin_smax_bits=1");
  applySetting(d, "lighting.tiles_per_clock=2");
  applySetting(d, "lighting.pixels_per_clock=4");
  applySetting(d, "cache.z.ways=8");
  applySetting(d, "stage1.shared_sample=true");
  const PipelineConfig c = loadPipelineConfig(d);
  EXPECT_DOUBLE_EQ(c.pipeline.clock_mhz, 500);
  EXPECT_EQ(c.pipeline.fifo_depth, 4u);
  EXPECT_DOUBLE_EQ(c.pipeline.quantum_ns, 250);
  EXPECT_DOUBLE_EQ(c.pipeline.watchdog_us, 10);
  EXPECT_EQ(c.setup.cycles_per_triangle, 2u);
  EXPECT_EQ(c.z.pixels_per_clock, 16u);
  EXPECT_DOUBLE_EQ(c.z.compression, 0.25);
  EXPECT_EQ(c.frame.tile_size, 16u);
  EXPECT_EQ(c.stage1.tiles_per_clock, 2u);
  EXPECT_TRUE(c.stage1.shared_sample);
  EXPECT_EQ(c.stage2.tiles_per_clock, 4u);
  EXPECT_EQ(c.stage2.pixels_per_clock, 32u);
  EXPECT_EQ(c.stage2.smin_smax_bits, 1u);
  EXPECT_EQ(c.lighting.tiles_per_clock, 2u);
  EXPECT_EQ(c.lighting.pixels_per_clock, 4u);
  // A partial cache section overrides its own defaults only.
  EXPECT_EQ(c.memory.caches.z.ways, 8u);
  EXPECT_EQ(c.memory.caches.z.size_bytes, 16384u);
}

TEST(PipelineConfig, ErrorsNameTheKey) {
  const struct {
    const char* setting;
    const char* message;
  } cases[] = {
      {"frame.tile_size=12", "frame.tile_size: must be 4, 8, 16 or 32"},
      {"stage1.tile_size=8", "stage1.tile_size: moved to frame.tile_size"},
      {"stage2.smin_smax_bits=4", "stage2.smin_smax_bits: must be 8 or 1"},
      {"stage2.pixels_per_clock=0", "stage2.pixels_per_clock: must be 1..4096"},
      {"cache.z.ways=0", "cache.z.ways: must be 1..64"},
      {"cache.psv.line_bytes=0", "cache.psv.line_bytes: must be a power of two in 4..4096"},
      {"cache.stencil.size_bytes=134217728", "cache.stencil.size_bytes: must be 1..67108864"},
      {"cache.psv.hit_cycles=100000", "cache.psv.hit_cycles: must be 0..1000"},
      {"cache.z.clock_mhz=1e-9", "cache.z.clock_mhz: must be in [1, 10000]"},
      {"pipeline.watchdog_us=1e-7", "pipeline.watchdog_us: must be in [1, 1000000000]"},
      {"stage2.outstanding=0", "stage2.outstanding: must be 1..1024"},
      {"pipeline.timing=ca", "pipeline.timing: must be lt or at"},
      {"pipeline.quantum_ns=1e-30", "pipeline.quantum_ns: must be in [1, 1000000000]"},
      {"pipeline.clock_mhz=1e-12", "pipeline.clock_mhz: must be in [1, 100000]"},
      {"dram.clock_mhz=1e-300", "dram.clock_mhz: must be in [1, 10000]"},
      // Found by config_fuzz: each a division by zero in the validation itself.
      {"dram.data_rate=0", "dram.data_rate: must be 1, 2, 4 or 8"},
      {"dram.row_bytes=0", "dram.row_bytes: must be a power of two"},
      {"dram.channels=0", "dram.channels: must be 1..64"},
      {"dram.banks=0", "dram.banks: must be a power of two in 1..64"},
      {"dram.t.tRCD=4000000000", "dram.t.tRCD: must be 1..10000"},
      {"dram.t.tRP=0", "dram.t.tRP: must be 1..10000"},
      {"dram.t.tREFI=2000000", "dram.t.tREFI: must be 0..1000000"},
      {"dram.preset=ddr9", "dram.preset: must be ddr-2004, gddr3 or gddr6, not 'ddr9'"},
      {"dram.bankz=4", "dram.bankz: unknown key"},
      {"dram.banks=four", "dram.banks: expected an unsigned integer"},
      {"dram.banks=-4", "dram.banks: expected an unsigned integer"},
      {"dram.row_bytes=8", "dram.row_bytes: must hold at least one burst"},
      {"dram.burst_length=3", "dram.burst_length: must be a multiple of data_rate"},
      {"dram.capacity_bytes=1000", "dram.capacity_bytes: must be a multiple of row_bytes"},
      {"dram.t.tRFC=3000", "dram.t.tRFC: must be shorter than tREFI"},
      {"cache.psv.write_back=1", "cache.psv.write_back: expected true or false"},
      {"cache.l2.size_bytes=1", "cache.l2: unknown key"},
      {"cache=5", "cache: expected an object"},
      {"cache.psv.size_bytes=1000", "cache.psv.size_bytes: must be a power-of-two number of sets"},
      {"z.compression=1", "z.compression: must be in [0, 1)"},
      {"z.compression=lots", "z.compression: expected a number"},
      {"pipeline.fifo_depth=-1", "pipeline.fifo_depth: expected an unsigned integer"},
      {"pipeline.speed=1", "pipeline.speed: unknown key"},
      {"stage9.x=1", "configuration.stage9: unknown key"},
      {"memory_map.psv_buffers=0", "memory_map.psv_buffers: must be 1..1024"},
      {"stage1.shared_sample=1", "stage1.shared_sample: expected true or false"},
      {"stage1.clear_block_pixels=48",
       "stage1.clear_block_pixels: must be a power of two in 4..256"},
      {"stage1.clear_block_pixels=4", "stage1.clear_block_pixels: must hold whole tiles"},
  };
  json big_tiles;
  applySetting(big_tiles, "frame.tile_size=32");
  applySetting(big_tiles, "stage1.shared_sample=true");
  EXPECT_THROW(
      {
        try {
          loadPipelineConfig(big_tiles);
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find(
                        "stage1.shared_sample: needs a 2x2 group of tiles within a clear block"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      ConfigError);
  // Each cache within its own limit, the three above their sum's: every pipeline of a run
  // allocates its caches whole (three of 64 MiB with four algorithms took 1.16 GB).
  json big_caches;
  for (const char* cache : {"psv", "z", "stencil"}) {
    applySetting(big_caches, std::string("cache.") + cache + ".size_bytes=33554432");
  }
  try {
    loadPipelineConfig(big_caches);
    ADD_FAILURE() << "three caches of 32 MiB were accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cache.*.size_bytes: the caches hold 100663296 bytes in "
                                         "all, above 67108864"),
              std::string::npos)
        << e.what();
  }
  for (const auto& c : cases) {
    json d;
    applySetting(d, c.setting);
    try {
      loadPipelineConfig(d);
      ADD_FAILURE() << c.setting << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.setting << ": " << e.what();
    }
  }
}

TEST(PipelineConfig, PresetThenOverridesWhateverTheOrder) {
  // The preset is written after the keys it must not override.
  const PipelineConfig c = loadPipelineConfig(json::parse(R"({
    "dram": {"banks": 8, "t": {"tRCD": 40}, "preset": "gddr6"},
    "cache": {"psv": {"size_bytes": 4096}, "z": {"ways": 8, "size_bytes": 16384}},
    "memory_map": {"psv_buffers": 8}
  })"));
  EXPECT_EQ(c.memory.dram.name, "gddr6");
  EXPECT_EQ(c.memory.dram.banks, 8u);
  EXPECT_EQ(c.memory.dram.t.tRCD, 40u);
  EXPECT_EQ(c.memory.dram.t.tCL, dramPreset("gddr6")->t.tCL);
  EXPECT_EQ(c.memory.dram.channels, dramPreset("gddr6")->channels);
  EXPECT_EQ(c.memory.caches.psv.size_bytes, 4096u);
  EXPECT_EQ(c.memory.caches.z.ways, 8u);
  EXPECT_EQ(c.memory.psv_buffers, 8u);
}

TEST(PipelineConfig, SettingsOverrideTheDocument) {
  json j = json::parse(R"({"dram": {"preset": "gddr3"}})");
  applySetting(j, "dram.banks=16");
  applySetting(j, "cache.psv.write_back=false");
  applySetting(j, "dram.preset=gddr6");
  const PipelineConfig c = loadPipelineConfig(j);
  EXPECT_EQ(c.memory.dram.name, "gddr6");
  EXPECT_EQ(c.memory.dram.banks, 16u);
  EXPECT_FALSE(c.memory.caches.psv.write_back);
  EXPECT_THROW(applySetting(j, "dram.banks"), ConfigError);
  EXPECT_THROW(applySetting(j, "=3"), ConfigError);
  EXPECT_THROW(applySetting(j, "dram..banks=3"), ConfigError);
  EXPECT_THROW(applySetting(j, "dram.banks.x=3"), ConfigError);
  // Keys of no parameter's shape are refused before anything is written.
  const json before = j;
  for (const char* bad : {"a.~=1", "a/b=1", "a.b.c.d.e.f.g.h.i=1"}) {
    EXPECT_THROW(applySetting(j, bad), ConfigError) << bad;
  }
  EXPECT_EQ(j, before);
}

TEST(PipelineConfig, DumpHoldsEveryParameterAndReadsBackToTheSameConfiguration) {
  json d;
  applySetting(d, "dram.preset=gddr3");
  applySetting(d, "dram.t.tRCD=20");
  applySetting(d, "frame.tile_size=16");
  applySetting(d, "z.compression=0.3");
  applySetting(d, "cache.stencil.write_allocate=false");
  const PipelineConfig c = loadPipelineConfig(d);
  const json dump = dumpPipelineConfig(c);
  for (const Parameter& p : parameterTable()) {
    std::string pointer = "/" + p.key;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    EXPECT_TRUE(dump.contains(json::json_pointer(pointer))) << p.key;
  }
  EXPECT_EQ(dump["dram"]["preset"], "gddr3");
  EXPECT_EQ(dump["dram"]["t"]["tRCD"], 20);
  EXPECT_EQ(dump["z"]["compression"], 0.3);
  // Read back, then dumped again: the same document, so the same configuration.
  EXPECT_EQ(dumpPipelineConfig(loadPipelineConfig(dump)), dump);
  EXPECT_EQ(dumpPipelineConfig(loadPipelineConfig(json::object())),
            dumpPipelineConfig(PipelineConfig{}));
}

TEST(PipelineConfig, EveryParameterIsDeclaredOnceWithADescriptionAndAnAllowedDefault) {
  std::set<std::string> keys;
  const PipelineConfig defaults;
  for (const Parameter& p : parameterTable()) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key << " declared twice";
    EXPECT_FALSE(p.description.empty()) << p.key;
    EXPECT_EQ(p.problem(defaults), std::nullopt) << p.key << ": the default is not allowed";
  }
}

// `key=value` settings as the README and docs/ write them for --set. No value holds a
// parenthesis, a bracket or a comma, so prose may close a setting with one.
std::vector<std::pair<std::string, std::string>> documentedSettings() {
  namespace fs = std::filesystem;
  const fs::path root(HSVSIM_SOURCE_DIR);
  std::vector<fs::path> files{root / "README.md"};
  for (const auto& entry : fs::directory_iterator(root / "docs")) {
    if (entry.path().extension() == ".md") files.push_back(entry.path());
  }
  const std::regex setting(
      R"(\b((?:pipeline|frame|setup|z|stage1|stage2|lighting|dram|cache|memory_map|rtl)\.[a-z0-9_.]+=[^\s`'"),\]]+))");
  std::vector<std::pair<std::string, std::string>> found;
  for (const fs::path& f : files) {
    std::stringstream text;
    text << std::ifstream(f).rdbuf();
    const std::string s = text.str();
    for (auto it = std::sregex_iterator(s.begin(), s.end(), setting); it != std::sregex_iterator();
         ++it) {
      found.emplace_back((*it)[1].str(), f.filename().string());
    }
  }
  return found;
}

TEST(PipelineConfig, EverySettingTheDocsShowIsAccepted) {
  const auto settings = documentedSettings();
  EXPECT_GE(settings.size(), 4u);
  for (const auto& [setting, file] : settings) {
    json d;
    applySetting(d, setting);
    EXPECT_NO_THROW(loadPipelineConfig(d)) << setting << " in " << file;
  }
}

}  // namespace
}  // namespace hsvsim::config
