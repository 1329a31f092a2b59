// `hsvsim config`: --list is the parameter table and docs/configuration.md holds it word for
// word; --dump is the complete resolved configuration and reads back to itself; every run
// writes it as config.json, and a run repeated from that file gives identical results.

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::runHsvsim;
using hsvsim::test::scratch;
using hsvsim::test::slurp;

TEST(ConfigCli, DocsTableIsTheParameterTable) {
  const CliResult r = runHsvsim("config --list --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string docs = slurp(fs::path(HSVSIM_SOURCE_DIR) / "docs" / "configuration.md");
  const std::string begin = "<!-- parameters: begin (hsvsim config --list --markdown) -->\n";
  const std::string end = "<!-- parameters: end -->";
  const auto b = docs.find(begin), e = docs.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(docs.substr(b + begin.size(), e - b - begin.size()), r.out)
      << "docs/configuration.md is out of date: put the output of "
         "`hsvsim config --list --markdown` between its parameter markers";
}

// The dotted keys of a dump's leaves, in its order.
void leafKeys(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [name, value] : j.items()) {
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (value.is_object()) {
      leafKeys(value, key, out);
    } else {
      out.insert(key);
    }
  }
}

TEST(ConfigCli, ListAndDumpNameTheSameParameters) {
  const CliResult list = runHsvsim("config --list"), dump = runHsvsim("config --dump");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  ASSERT_EQ(dump.exit_code, 0) << dump.err;
  std::istringstream lines(list.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("key ", 0), 0u) << line;
  std::set<std::string> listed, dumped;
  while (std::getline(lines, line)) {
    const std::string key = line.substr(0, line.find(' '));
    EXPECT_TRUE(listed.insert(key).second) << key << " listed twice";
  }
  leafKeys(nlohmann::json::parse(dump.out), "", dumped);
  EXPECT_EQ(listed, dumped);
  EXPECT_GT(listed.size(), 50u);
  EXPECT_EQ(listed.count("frame.tile_size"), 1u);
  EXPECT_EQ(listed.count("stage2.outstanding"), 1u);
}

TEST(ConfigCli, DumpIsCompleteAndReadsBackToItself) {
  const fs::path dir = scratch("dump");
  fs::create_directories(dir);
  const CliResult r = runHsvsim(
      "config --dump --set dram.preset=gddr6 --set frame.tile_size=16 "
      "--set z.compression=0.375 --set cache.psv.size_bytes=8192");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json dump = nlohmann::json::parse(r.out);
  EXPECT_EQ(dump["dram"]["preset"], "gddr6");
  EXPECT_EQ(dump["dram"]["channels"], 16);
  EXPECT_EQ(dump["frame"]["tile_size"], 16);
  EXPECT_EQ(dump["cache"]["z"]["size_bytes"], 16384) << "defaults are dumped too";
  std::ofstream(dir / "config.json") << r.out;
  const CliResult again = runHsvsim("config --dump --config " + (dir / "config.json").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
}

TEST(ConfigCli, BadUsageAndBadKeysExitTwo) {
  for (const std::string args :
       {"config", "config --dump --list", "config --list --set frame.tile_size=8",
        "config --dump --markdown", "config --dump --set stage1.tile_size=16",
        "config --dump --set frame.tile_size=12"}) {
    const CliResult r = runHsvsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_NE(runHsvsim("config --dump --set stage1.tile_size=16")
                .err.find("stage1.tile_size: moved to frame.tile_size"),
            std::string::npos);
}

// `--config NAME` selects configs/NAME.json; the paper's holds its stated assumptions
// (docs/validation.md). An unknown name lists the built-in ones.
TEST(ConfigCli, NamedConfigurationIsSelectedByName) {
  const CliResult r = runHsvsim("config --dump --config paper-2004");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto dump = nlohmann::json::parse(r.out);
  EXPECT_EQ(dump["stage1"]["shared_sample"], true);
  EXPECT_EQ(dump["stage2"]["depth_bounds_test"], "tile");
  EXPECT_EQ(dump["stage2"]["depth_reads"], "undecided");
  EXPECT_EQ(dump["cache"]["psv"]["size_bytes"], 2048);
  EXPECT_EQ(dump["memory_map"]["delay_stream_bytes"], 1048576);
  EXPECT_EQ(dump["z"]["compression"], 0.5);
  EXPECT_EQ(dump["frame"]["tile_size"], 8);
  const CliResult bad = runHsvsim("config --dump --config paper-2005");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("paper-2005: no such configuration file or built-in configuration "
                         "(built-in: paper-2004"),
            std::string::npos)
      << bad.err;
}

TEST(ConfigCli, RunRepeatedFromItsOwnConfigGivesIdenticalResults) {
  const fs::path first = scratch("first"), second = scratch("second");
  const std::string input = "run --scene box --frames 0..0 --no-images --quiet ";
  CliResult r = runHsvsim(input +
                          "--set stage2.pixels_per_clock=8 --set cache.psv.size_bytes=4096 "
                          "--set dram.preset=gddr3 --out " +
                          first.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json config = nlohmann::json::parse(slurp(first / "config.json"));
  EXPECT_EQ(config["stage2"]["pixels_per_clock"], 8);
  EXPECT_EQ(config["dram"]["preset"], "gddr3");
  // The stamp of the hsvsim that ran it, which the configuration reader passes over.
  EXPECT_EQ(config["hsvsim"], nlohmann::json::parse(slurp(first / "stats.json"))["hsvsim"]);
  r = runHsvsim(input + "--config " + (first / "config.json").string() + " --out " +
                second.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every counter, time and statistic: the wall-clock time is apart, in wall_time.json.
  for (const char* f : {"report.csv", "config.json", "stats.json"}) {
    EXPECT_EQ(slurp(first / f), slurp(second / f)) << f;
  }
}

}  // namespace
