// `hsvsim run`, `hsvsim check` and `hsvsim` with no arguments: the TLM model checked
// against golden from the command line, deterministic outputs, and bad stimuli,
// configurations and arguments failing cleanly with no partial output.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "stimuli/stream_writer.h"
#include "support/cli_runner.h"
#include "support/test_frames.h"

namespace hsvsim::test {
namespace {

namespace fs = std::filesystem;

std::string smallStream(const fs::path& dir) {
  fs::create_directories(dir);
  const std::string path = (dir / "s.hsvb").string();
  stimuli::writeStream(path, {randomFrame(11, 128, 96), randomFrame(12, 128, 96)});
  return path;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(RunCli, RunIsBitExactAndDeterministic) {
  const fs::path dir = scratch("run");
  const std::string stream = smallStream(dir);
  std::string stats[2], csv[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = dir / ("out" + std::to_string(i));
    const CliResult r = runHsvsim("run --stream " + stream + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.out, "bit-exact vs golden"), 4u) << r.out;
    EXPECT_NE(r.out.find("PSV BW from PSV cache (MB)"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("SystemC"), std::string::npos) << "stdout holds the report only";
    for (const char* f : {"report.txt", "report.csv", "stats.json"}) {
      EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    char frame[32];
    std::snprintf(frame, sizeof frame, "frame_%04u", randomFrame(11, 128, 96).index);
    for (const char* f : {"figure1.png", "depth.pfm", "h/stencil.pgm", "bf/shadow.pgm"}) {
      EXPECT_TRUE(fs::exists(out / frame / f)) << f;
    }
    auto j = nlohmann::json::parse(slurp(out / "stats.json"));
    EXPECT_EQ(j["model"], "tlm");
    EXPECT_EQ(j["algorithms"]["h"]["frames"].size(), 2u);
    EXPECT_EQ(j["modules"]["h.stage2"]["stencil_tiles_read"]["unit"], "tiles");
    j.erase("wall_seconds");
    stats[i] = j.dump();
    csv[i] = slurp(out / "report.csv");
  }
  EXPECT_EQ(stats[0], stats[1]) << "two runs must give identical counters and times";
  EXPECT_EQ(csv[0], csv[1]);
}

TEST(RunCli, CheckExitsZeroOnlyWhenBitExact) {
  const fs::path dir = scratch("check");
  const std::string stream = smallStream(dir);
  CliResult r = runHsvsim("check --stream " + stream);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact vs golden (2 frames)"), 4u) << r.out;
  // Degraded configurations are still exact.
  r = runHsvsim("check --stream " + stream +
                " --set memory_map.delay_stream_bytes=1024 --set memory_map.psv_buffers=1"
                " --set cache.psv.size_bytes=64 --set cache.psv.ways=1 --algorithm h,hdb");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact"), 2u) << r.out;
}

TEST(RunCli, BadStimuliNameTheLine) {
  const fs::path dir = scratch("stimuli");
  fs::create_directories(dir);
  const std::string header = "hsvs 1\nframe 0 32 32\n";
  const std::string tri = "0 0 0 1 1 0 0 1 0 1 0 1\n";
  const struct {
    const char* name;
    std::string text;
    const char* message;
  } cases[] = {
      {"unclosed.hsvs", header + "bsv 1 zfail\nsv " + tri + "end_frame\n", ":5:"},
      {"outside.hsvs", header + "sv " + tri + "end_frame\n", ":3: 'sv' outside"},
      {"nan.hsvs", header + "bsv 1 zfail\nsv 0 0 nan 1 1 0 0 1 0 1 0 1\nesv\nend_frame\n", ":4:"},
  };
  for (const auto& c : cases) {
    const std::string path = (dir / c.name).string();
    std::ofstream(path) << c.text;
    const CliResult r = runHsvsim("check --stream " + path);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(path + c.message), std::string::npos) << c.name << ": " << r.err;
  }
}

TEST(RunCli, BadConfigurationNamesTheKeyAndWritesNothing) {
  const fs::path dir = scratch("config");
  const std::string stream = smallStream(dir);
  const fs::path out = dir / "out";
  const struct {
    std::string args;
    const char* message;
  } cases[] = {
      {"--set stage1.tile_size=12", "stage1.tile_size: must be 4, 8, 16 or 32"},
      {"--set cache.l2.size_bytes=1", "cache.l2: unknown key"},
      {"--set stage2.smin_smax_bits=true", "stage2.smin_smax_bits: expected an unsigned integer"},
      {"--set dram.preset=ddr9", "dram.preset: unknown preset 'ddr9'"},
      {"--set stage3.x=1", "configuration.stage3: unknown key"},
      {"--config " + (dir / "missing.json").string(), "missing.json: cannot be opened"},
  };
  for (const auto& c : cases) {
    const CliResult r =
        runHsvsim("run --stream " + stream + " " + c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  std::ofstream(dir / "broken.json") << "{\"stage2\": ";
  const CliResult r = runHsvsim("run --stream " + stream + " --config " +
                                (dir / "broken.json").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("broken.json: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCli, NoArgumentsRunsTheDefaultSceneOnTheModel) {
  const fs::path dir = scratch("default");
  fs::create_directories(dir);
  const CliResult r = runHsvsim("", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("hsvsim TLM model: scene knights"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, "bit-exact vs golden"), 4u) << r.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "stats.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "frame_0000" / "figure1.png"));
}

}  // namespace
}  // namespace hsvsim::test
