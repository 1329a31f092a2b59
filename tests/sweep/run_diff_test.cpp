// `hsvsim diff` (sweep/run_diff.h): two stats.json documents compared value by value, frames
// paired by their index, numbers within a relative tolerance; and the command on two runs and
// two sweeps, with its exit codes.

#include "sweep/run_diff.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"

namespace hsvsim::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using test::CliResult;
using test::runHsvsim;
using test::scratch;
using test::slurp;

// A TLM stats.json of two frames with one statistic.
Json stats(const Json& frames, const Json& per_frame) {
  Json total = 0;
  for (const Json& v : per_frame) total = total.get<double>() + v.get<double>();
  return Json{
      {"model", "tlm"},
      {"frames", frames},
      {"timing", "lt"},
      {"algorithms",
       {{"h",
         {{"bit_exact", true},
          {"bound_by", "fill"},
          {"statistics",
           {{"tiles_lit", {{"unit", "tiles"}, {"per_frame", per_frame}, {"total", total}}}}}}}}}};
}

DiffResult diff(const Json& a, const Json& b, double tolerance = 0) {
  DiffResult r;
  diffStats(a, b, "", DiffOptions{tolerance}, r);
  return r;
}

TEST(RunDiff, EqualDocumentsHaveNoDifference) {
  const DiffResult r = diff(stats({0, 1}, {10, 20}), stats({0, 1}, {10, 20}));
  EXPECT_TRUE(r.equal()) << r.text;
  EXPECT_EQ(r.text, "");
  // frames and timing and model; bit_exact and bound_by; two frames and the total.
  EXPECT_EQ(r.compared, 8u);
}

TEST(RunDiff, AFrameThatDiffersIsNamedWithItsTotal) {
  const DiffResult r = diff(stats({0, 1}, {10, 20}), stats({0, 1}, {10, 22}));
  EXPECT_EQ(r.differing, 2u);  // frame 1 and the total
  EXPECT_EQ(r.text, "h tiles_lit (tiles): frame 1 20 -> 22 (+10%); total 30.0 -> 32.0 (+6.67%)\n");
}

TEST(RunDiff, ToleranceIsRelative) {
  EXPECT_TRUE(diff(stats({0}, {1000}), stats({0}, {1009}), 0.01).equal());
  EXPECT_FALSE(diff(stats({0}, {1000}), stats({0}, {1011}), 0.01).equal());
}

TEST(RunDiff, FramesArePairedByTheirIndex) {
  // B ran frame 1 alone: its value is compared with A's frame 1, and the frame lists differ.
  const DiffResult r = diff(stats({0, 1}, {10, 20}), stats({1}, {20}));
  EXPECT_NE(r.text.find("frames: [0,1] -> [1]"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("frame 1 "), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("total 30.0 -> 20.0"), std::string::npos) << r.text;
}

TEST(RunDiff, WhatOnlyOneSideHasIsADifference) {
  Json b = stats({0}, {10});
  b["algorithms"]["h"]["statistics"]["tiles_shadowed"] =
      b["algorithms"]["h"]["statistics"]["tiles_lit"];
  b["algorithms"]["h"]["bound_by"] = "bandwidth";
  const DiffResult r = diff(stats({0}, {10}), b);
  EXPECT_EQ(r.differing, 2u);
  EXPECT_NE(r.text.find("h bound_by: \"fill\" -> \"bandwidth\""), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("h tiles_shadowed: only in B"), std::string::npos) << r.text;
}

TEST(RunDiff, TwoRunsOfTheSameInputsAreEqualAndAChangeIsNamed) {
  const std::string run =
      "run --scene simple --frames 0..1 --resolution 64x48 --algorithm h "
      "--no-images --quiet --out ";
  const fs::path a = scratch("diff_a"), b = scratch("diff_b"), c = scratch("diff_c");
  ASSERT_EQ(runHsvsim(run + a.string()).exit_code, 0);
  ASSERT_EQ(runHsvsim(run + b.string()).exit_code, 0);
  ASSERT_EQ(runHsvsim(run + c.string() + " --set dram.preset=gddr3").exit_code, 0);
  // The wall-clock time lives apart: the statistics are the same file.
  EXPECT_EQ(slurp(a / "stats.json"), slurp(b / "stats.json"));
  EXPECT_NE(slurp(a / "wall_time.json").find("\"wall_seconds\": "), std::string::npos);
  CliResult r = runHsvsim("diff " + a.string() + " " + b.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("hsvsim diff: equal, "), std::string::npos) << r.out;
  r = runHsvsim("diff " + a.string() + " " + c.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("configuration dram.preset: \"ddr-2004\" -> \"gddr3\"\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("h simulated_time.shadow (ns): frame 0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" values differ\n"), std::string::npos) << r.out;
}

TEST(RunDiff, SweepsArePairedByPoint) {
  const fs::path dir = scratch("diff_sweeps");
  const auto sweep = [&](const std::string& name, const std::string& values) {
    const std::string spec = test::writeSpec(dir / name, R"({
      "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
      "algorithms": ["h"],
      "axes": [{"key": "cache.psv.size_bytes", "values": )" + values +
                                                             "}]}");
    EXPECT_EQ(runHsvsim("sweep " + spec + " --out " + (dir / name / "out").string()).exit_code, 0);
    return (dir / name / "out").string();
  };
  const std::string a = sweep("a", "[1024, 4096]"), b = sweep("b", "[1024, 2048]");
  const CliResult r = runHsvsim("diff " + a + " " + b);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("point 1 (cache.psv.size_bytes=4096, scene=simple): only in A\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("point 1 (cache.psv.size_bytes=2048, scene=simple): only in B\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("hsvsim diff: 2 of "), std::string::npos) << r.out;  // point 0 is equal
  EXPECT_EQ(runHsvsim("diff " + a + " " + a).exit_code, 0);
}

TEST(RunDiff, WhatIsNotAResultIsAUsageError) {
  const fs::path dir = scratch("diff_bad");
  fs::create_directories(dir / "empty");
  CliResult r = runHsvsim("diff " + (dir / "empty").string() + " " + (dir / "empty").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("neither a run directory (stats.json) nor a sweep directory"),
            std::string::npos)
      << r.err;
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "stats.json") << R"({"model": "tlm", "frames": [0]})";
  r = runHsvsim("diff " + (dir / "run").string() + " " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "run" / "stats.json").string()), std::string::npos) << r.err;
  EXPECT_EQ(runHsvsim("diff " + (dir / "run").string() + " x --tolerance -1").exit_code, 2);
}

}  // namespace
}  // namespace hsvsim::sweep
