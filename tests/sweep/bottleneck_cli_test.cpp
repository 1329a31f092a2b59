// `hsvsim run --bottleneck` and a sweep's "bottleneck": on constructed cases whose answer is
// known, the study names the resource the case starves; every measured resource's speedup
// is in stats.json and results.csv; the options it refuses.
//
// The cases (docs/exploration.md, "What bounds a frame"): with the default units and DRAM,
// knights and powerplant wait on the DRAM's latency first, so each case makes the other
// resources plentiful. FAST: every unit eight tiles and 64 pixels a clock; IDEAL: DRAM
// timings at their floor on a 4 GHz command clock.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::runHsvsim;
using hsvsim::test::scratch;
using hsvsim::test::slurp;
using hsvsim::test::writeSpec;
using Json = nlohmann::json;

const std::string kFastUnits =
    " --set stage1.tiles_per_clock=8 --set stage2.tiles_per_clock=8"
    " --set stage2.pixels_per_clock=64 --set z.pixels_per_clock=64"
    " --set lighting.tiles_per_clock=8 --set lighting.pixels_per_clock=64";
const std::string kIdealDram =
    " --set dram.clock_mhz=4000 --set dram.t.tRCD=1 --set dram.t.tCL=1 --set dram.t.tCWL=0"
    " --set dram.t.tRP=1 --set dram.t.tRAS=1 --set dram.t.tWR=0 --set dram.t.tWTR=0"
    " --set dram.t.tRRD=0 --set dram.t.tREFI=0";

// H on frame 0 of `scene` at 320x256 with the study; its stats.json's H entry.
Json studied(const std::string& name, const std::string& scene, const std::string& settings) {
  const fs::path out = scratch(name);
  const CliResult r = runHsvsim("run --scene " + scene +
                                " --frames 0 --resolution 320x256 --algorithm h --no-images "
                                "--bottleneck -j 2 --out " +
                                out.string() + settings);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Bottleneck: frame-time speedup"), std::string::npos) << r.out;
  return Json::parse(slurp(out / "stats.json"))["algorithms"]["h"];
}

// The resource whose statistic is largest, as the study's verdict must name.
std::string largestSpeedup(const Json& h) {
  std::string best;
  double most = 0;
  for (const auto& [name, s] : h["statistics"].items()) {
    if (name.rfind("bottleneck.", 0) != 0) continue;
    EXPECT_EQ(s["unit"], "x");
    if (s["total"].get<double>() > most) {
      most = s["total"].get<double>();
      best = name.substr(11);
    }
  }
  return best;
}

TEST(BottleneckCli, ATinyPsvCacheBoundsTheFrame) {
  const Json h = studied("psv", "knights", kFastUnits + " --set cache.psv.size_bytes=256");
  EXPECT_EQ(h["bound_by"], "psv_cache") << h["bound_by_detail"];
  EXPECT_EQ(largestSpeedup(h), "psv_cache");
  EXPECT_NE(h["bound_by_detail"].get<std::string>().find("heuristic: "), std::string::npos);
}

TEST(BottleneckCli, ASlowDramBoundsTheFrameByItsBandwidth) {
  const Json h = studied("dram", "knights", " --set dram.bus_bits=8");
  EXPECT_EQ(h["bound_by"], "dram_bandwidth") << h["bound_by_detail"];
  EXPECT_EQ(largestSpeedup(h), "dram_bandwidth");
}

TEST(BottleneckCli, StageOneAtOneTileAClockBoundsPowerplant) {
  const Json h =
      studied("stage1", "powerplant", kFastUnits + kIdealDram + " --set stage1.tiles_per_clock=1");
  EXPECT_EQ(h["bound_by"], "stage1_rate") << h["bound_by_detail"];
  // The DRAM's timings are at their floor: its latency cannot be halved, and is not run.
  EXPECT_FALSE(h["statistics"].contains("bottleneck.dram_latency"));
}

TEST(BottleneckCli, ATooSmallDelayStreamBoundsTheFrame) {
  // 64 kB of the 449 kB knights' volumes fill at 320x256.
  const Json h = studied("ring", "knights",
                         kFastUnits + kIdealDram + " --set memory_map.delay_stream_bytes=65536");
  EXPECT_EQ(h["bound_by"], "delay_stream") << h["bound_by_detail"];
}

TEST(BottleneckCli, RefusesJobsWithoutTheStudyAndAnInjectedFault) {
  const fs::path out = scratch("refused");
  CliResult r = runHsvsim("run --scene simple --frames 0 -j 2 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("-j applies to --bottleneck"), std::string::npos) << r.err;
  r = runHsvsim("run --scene simple --frames 0 --bottleneck --inject stage2-skips-tile --out " +
                out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bottleneck measures the design as configured"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "bottleneck"));
}

TEST(BottleneckCli, ASweepStudiesEachPointAndResultsHoldEverySpeedup) {
  const fs::path dir = scratch("sweep");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["h"],
    "bottleneck": true,
    "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 4096]}]})");
  const CliResult r = runHsvsim("sweep " + spec + " -j 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(dir / "out" / "results.csv"));
  std::string header, row;
  std::getline(csv, header);
  for (const char* column : {"bottleneck.psv_cache", "bottleneck.dram_latency", "bound_by"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
  }
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 2);

  const CliResult bad = runHsvsim(
      "sweep " +
      writeSpec(scratch("bad"), R"({"scenes": [{"scene": "simple"}], "bottleneck": "yes"})") +
      " --out " + scratch("bad-out").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bottleneck: expected true or false"), std::string::npos) << bad.err;
}

}  // namespace
