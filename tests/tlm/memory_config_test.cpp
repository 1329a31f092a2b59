// The memory configuration: presets and overrides, --set, and errors that name the key.

#include <gtest/gtest.h>

#include "tlm/memory_config.h"

namespace hsvsim::mem {
namespace {

using Json = nlohmann::json;

std::string errorOf(const Json& j) {
  try {
    loadMemoryConfig(j);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MemoryConfig, DefaultsModelThePapersSetup) {
  const MemoryConfig c = loadMemoryConfig(Json::object());
  EXPECT_EQ(c.dram.name, "ddr-2004");
  EXPECT_EQ(c.caches.at("psv").size_bytes, 2048u);
  EXPECT_EQ(c.delay_stream_bytes, 1u << 20);
}

TEST(MemoryConfig, PresetThenOverrides) {
  const MemoryConfig c = loadMemoryConfig(Json::parse(R"({
    "dram": {"preset": "gddr6", "banks": 8, "t": {"tRCD": 40}},
    "cache": {"psv": {"size_bytes": 4096}, "z": {"ways": 8, "size_bytes": 16384}},
    "memory_map": {"psv_buffers": 8}
  })"));
  EXPECT_EQ(c.dram.name, "gddr6");
  EXPECT_EQ(c.dram.banks, 8u);
  EXPECT_EQ(c.dram.t.tRCD, 40u);
  EXPECT_EQ(c.dram.t.tCL, dramPreset("gddr6")->t.tCL);
  EXPECT_EQ(c.caches.at("psv").size_bytes, 4096u);
  EXPECT_EQ(c.caches.at("z").ways, 8u);
  EXPECT_EQ(c.psv_buffers, 8u);
}

TEST(MemoryConfig, ErrorsNameTheKey) {
  EXPECT_EQ(errorOf(Json::parse(R"({"dram": {"bankz": 4}})")), "dram.bankz: unknown key");
  EXPECT_EQ(errorOf(Json::parse(R"({"dram": {"banks": "four"}})")),
            "dram.banks: expected an unsigned integer");
  EXPECT_EQ(errorOf(Json::parse(R"({"dram": {"banks": -4}})")),
            "dram.banks: expected an unsigned integer");
  EXPECT_NE(errorOf(Json::parse(R"({"dram": {"preset": "ddr9"}})"))
                .find("dram.preset: unknown preset 'ddr9'"),
            std::string::npos);
  EXPECT_NE(errorOf(Json::parse(R"({"dram": {"t": {"tRP": 0}}})")).find("dram.t:"),
            std::string::npos);
  EXPECT_EQ(errorOf(Json::parse(R"({"cache": {"psv": {"write_back": 1}}})")),
            "cache.psv.write_back: expected true or false");
  EXPECT_EQ(errorOf(Json::parse(R"({"cache": {"l2": {}}})")), "cache.l2: unknown key");
  EXPECT_NE(errorOf(Json::parse(R"({"cache": {"psv": {"size_bytes": 1000}}})"))
                .find("cache.psv.size_bytes"),
            std::string::npos);
  EXPECT_EQ(errorOf(Json::parse(R"({"memory_map": {"psv_buffers": 0}})")),
            "memory_map.psv_buffers: must be 1..1024");
}

TEST(MemoryConfig, SettingsOverrideTheDocument) {
  Json j = Json::parse(R"({"dram": {"preset": "gddr3"}})");
  applySetting(j, "dram.banks=16");
  applySetting(j, "cache.psv.write_back=false");
  applySetting(j, "dram.preset=gddr6");
  const MemoryConfig c = loadMemoryConfig(j);
  EXPECT_EQ(c.dram.name, "gddr6");
  EXPECT_EQ(c.dram.banks, 16u);
  EXPECT_FALSE(c.caches.at("psv").write_back);
  EXPECT_THROW(applySetting(j, "dram.banks"), ConfigError);
  EXPECT_THROW(applySetting(j, "=3"), ConfigError);
  EXPECT_THROW(applySetting(j, "dram..banks=3"), ConfigError);
  EXPECT_THROW(applySetting(j, "dram.banks.x=3"), ConfigError);
}

}  // namespace
}  // namespace hsvsim::mem
