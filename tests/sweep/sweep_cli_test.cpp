// `hsvsim sweep`: points in their own processes and directories, results.csv over all of
// them, resume by content (a point runs again when its inputs change, a rebuilt model
// included), a failing point recorded while the others go on, and --status.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "support/cli_runner.h"
#include "support/terminal_runner.h"
#include "tlm/traffic_class.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::runHsvsim;
using hsvsim::test::runOnTerminal;
using hsvsim::test::scratch;
using hsvsim::test::slurp;
using hsvsim::test::writeSpec;

// A CSV row without quoted fields.
std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  if (!row.empty() && row.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const char* kTwoPoints = R"({
  "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
  "algorithms": ["h"],
  "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 4096]}]})";

TEST(SweepCli, EveryPointRunsInItsDirectoryAndResultsHoldEveryRow) {
  const fs::path dir = scratch("sweep");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const CliResult r = runHsvsim("sweep " + spec + " -j 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto index = nlohmann::json::parse(slurp(dir / "out" / "sweep.json"));
  ASSERT_EQ(index["points"].size(), 2u);
  for (const auto& p : index["points"]) {
    const fs::path point = dir / "out" / "points" / p["id"].get<std::string>();
    for (const char* f : {"config.json", "stats.json", "report.csv", "log.txt", "point.json"}) {
      EXPECT_TRUE(fs::exists(point / f)) << point / f;
    }
    const auto config = nlohmann::json::parse(slurp(point / "config.json"));
    EXPECT_EQ(config["cache"]["psv"]["size_bytes"], p["axes"]["cache.psv.size_bytes"]);
  }
  const auto rows = lines(slurp(dir / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 3u);  // header, one frame of one algorithm per point
  EXPECT_EQ(rows[0].rfind("point,id,status,exit_code,scene,cache.psv.size_bytes,frames,", 0), 0u);
  // The hsvsim that ran the point, as its stats.json and point.json record it.
  const fs::path first_point = dir / "out" / "points" / index["points"][0]["id"].get<std::string>();
  const auto stats = nlohmann::ordered_json::parse(slurp(first_point / "stats.json"));
  const std::string version = stats["hsvsim"]["version"], commit = stats["hsvsim"]["commit"];
  EXPECT_EQ(nlohmann::json::parse(slurp(first_point / "point.json"))["hsvsim"]["commit"], commit);
  EXPECT_EQ(rows[1].rfind("0," + index["points"][0]["id"].get<std::string>() +
                              ",done,0,simple,1024,0..0,64x48,lt,h,0,1,",
                          0),
            0u)
      << rows[1];
  // What bound the run, as the point's stats.json says.
  const std::string bound = stats["algorithms"]["h"]["bound_by"].get<std::string>();
  EXPECT_FALSE(bound.empty());
  EXPECT_NE(rows[1].find(",h,0,1," + bound + ","), std::string::npos) << rows[1];
  // Every statistic of stats.json is a column, in its order, with the frame's value; the
  // DRAM's total is the sum of its classes.
  const std::vector<std::string> header = fields(rows[0]), row = fields(rows[1]);
  ASSERT_EQ(row.size(), header.size());
  std::map<std::string, std::string> value;
  for (std::size_t i = 0; i < header.size(); ++i) value[header[i]] = row[i];
  std::vector<std::string> statistics;
  for (const auto& [name, s] : stats["algorithms"]["h"]["statistics"].items()) {
    EXPECT_EQ(value[name], s["per_frame"][0].dump()) << name;
    statistics.push_back(name);
  }
  EXPECT_GT(statistics.size(), 150u);
  // The frame's time beside its passes'.
  const double frame_ns = std::stod(value["simulated_time.prepass"]) +
                          std::stod(value["simulated_time.shadow"]) +
                          std::stod(value["simulated_time.lighting"]);
  EXPECT_GT(frame_ns, 0);
  EXPECT_NEAR(std::stod(value["frame_ns"]), frame_ns, frame_ns * 1e-9);
  const auto first = std::find(header.begin(), header.end(), "frame_ns") + 1;
  EXPECT_EQ(std::vector<std::string>(first, first + static_cast<std::ptrdiff_t>(statistics.size())),
            statistics);
  EXPECT_EQ(std::vector<std::string>(header.end() - 3, header.end()),
            (std::vector<std::string>{"hsvsim_version", "hsvsim_commit", "error"}));
  EXPECT_EQ(value["hsvsim_version"], version);
  EXPECT_EQ(value["hsvsim_commit"], commit);
  std::uint64_t sum = 0;
  for (const char* direction : {"read", "written"}) {
    for (std::size_t c = 0; c < hsvsim::mem::kTrafficClassCount; ++c) {
      const std::string cls(
          hsvsim::mem::trafficClassName(static_cast<hsvsim::mem::TrafficClass>(c)));
      sum += std::stoull(value["memory.dram.bytes_" + std::string(direction) + "." + cls]);
    }
  }
  EXPECT_GT(sum, 0u);
  EXPECT_EQ(value["memory.dram.bytes"], std::to_string(sum));
  EXPECT_NE(value["stage1.stalled_time"], "");
  EXPECT_NE(value["psv_pool.stalls"], "");
  EXPECT_NE(index["points"][0]["id"], index["points"][1]["id"]);
  const CliResult status = runHsvsim("sweep --status " + (dir / "out").string());
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("2 points, 2 done, 0 failed, 0 not run"), std::string::npos)
      << status.out;
}

TEST(SweepCli, PointOfAChangedSpecIsRefused) {
  const fs::path dir = scratch("changed");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const std::string out = (dir / "out").string();
  ASSERT_EQ(runHsvsim("sweep " + spec + " --out " + out).exit_code, 0);
  writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["h"],
    "axes": [{"key": "cache.psv.size_bytes", "values": [8192, 4096]}]})");
  const CliResult r = runHsvsim("sweep " + spec + " --out " + out + " --point 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("changed since"), std::string::npos) << r.err;
}

TEST(SweepCli, ResumeRunsOnlyWhatIsNotDoneWithTheSameInputs) {
  const fs::path dir = scratch("resume");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const std::string out = (dir / "out").string();
  ASSERT_EQ(runHsvsim("sweep " + spec + " --out " + out).exit_code, 0);
  CliResult r = runHsvsim("sweep " + spec + " --out " + out + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 points, 0 run, 0 failed"), std::string::npos) << r.out;
  // A point whose run was interrupted has no marker: it runs again, alone.
  const auto index = nlohmann::json::parse(slurp(dir / "out" / "sweep.json"));
  fs::remove(dir / "out" / "points" / index["points"][1]["id"].get<std::string>() / "point.json");
  r = runHsvsim("sweep " + spec + " --out " + out + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 points, 1 run, 0 failed"), std::string::npos) << r.out;
  // Without --resume every point runs.
  r = runHsvsim("sweep " + spec + " --out " + out);
  EXPECT_NE(r.out.find("2 points, 2 run, 0 failed"), std::string::npos) << r.out;
}

TEST(SweepCli, ChangedModelBytesRunThePointAgain) {
  const fs::path dir = scratch("model");
  const fs::path models = fs::path(HSVSIM_SOURCE_DIR) / "stimuli" / "scenes";
  fs::create_directories(dir / "models" / "Box");
  for (const char* f : {"Box.gltf", "Box0.bin"}) {
    fs::copy_file(models / "models" / "Box" / f, dir / "models" / "Box" / f);
  }
  fs::copy_file(models / "box.json", dir / "box.json");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "box.json", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["h"]})");
  const std::string out = (dir / "out").string();
  ASSERT_EQ(runHsvsim("sweep " + spec + " --out " + out).exit_code, 0);
  CliResult r = runHsvsim("sweep " + spec + " --out " + out + " --resume");
  EXPECT_NE(r.out.find("1 points, 0 run"), std::string::npos) << r.out;
  // The same geometry in other bytes: the model file is part of the point's identity.
  auto gltf = nlohmann::json::parse(slurp(dir / "models" / "Box" / "Box.gltf"));
  gltf["asset"]["generator"] = "rewritten";
  std::ofstream(dir / "models" / "Box" / "Box.gltf") << gltf.dump(1);
  r = runHsvsim("sweep " + spec + " --out " + out + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 points, 1 run, 0 failed"), std::string::npos) << r.out;
}

// Regression: a scene file named relative to a spec given by a relative path resolved to
// another path in the point's process (which gets the spec's absolute path), so every such
// point failed with "changed since sweep.json was written"; and the point's identity held
// that path, so --resume with the spec named otherwise ran it again.
TEST(SweepCli, SceneFileRelativeToASpecNamedRelativelyRuns) {
  const fs::path dir = scratch("relative_scene");
  fs::create_directories(dir / "scenes");
  std::ofstream(dir / "scenes" / "one.json") << R"({"name": "one", "resolution": [64, 48],
    "frames": 1, "camera": {"path": [{"time": 0, "eye": [0, 3, 6], "target": [0, 0, 0]}]},
    "light": {"path": [{"time": 0, "position": [2, 5, 2]}]},
    "objects": [{"floor": {"size": 6, "cells": 2}, "casts": false},
                {"tiers": {"rings": 2, "segments": 6, "inner_radius": 1, "solid": true}}]})";
  writeSpec(dir, R"({"scenes": ["scenes/one.json"], "algorithms": ["h"]})");
  const CliResult r = runHsvsim("sweep spec.json --out out", dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 points, 1 run, 0 failed"), std::string::npos) << r.out << r.err;
  const std::vector<std::string> rows = lines(slurp(dir / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(fields(rows[1])[4], "scenes/one.json") << rows[1];
  // The same spec named by its absolute path from elsewhere: the same point, nothing to run.
  const CliResult again = runHsvsim(
      "sweep " + (dir / "spec.json").string() + " --out " + (dir / "out").string() + " --resume",
      dir.parent_path().string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("1 points, 0 run"), std::string::npos) << again.out << again.err;
}

// A rule between keys fails a point alone (a value out of its own range is refused before
// any point runs: SweepRobustness).
TEST(SweepCli, FailingPointIsRecordedAndTheOthersGoOn) {
  const fs::path dir = scratch("failing");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["h"],
    "axes": [{"key": "stage1.clear_block_pixels", "values": [4, 32]}]})");
  const std::string out = (dir / "out").string();
  const CliResult r = runHsvsim("sweep " + spec + " --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("2 points, 2 run, 1 failed"), std::string::npos) << r.out;
  const auto rows = lines(slurp(dir / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NE(rows[1].find(",failed,2,simple,4,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[1].find("stage1.clear_block_pixels: must hold whole tiles"), std::string::npos)
      << rows[1];
  EXPECT_NE(rows[2].find(",done,0,simple,32,"), std::string::npos) << rows[2];
  const CliResult status = runHsvsim("sweep --status " + out);
  EXPECT_EQ(status.exit_code, 1);
  EXPECT_NE(status.out.find("point 0 (simple, stage1.clear_block_pixels=4): "
                            "stage1.clear_block_pixels: must hold whole tiles"),
            std::string::npos)
      << status.out;
  // The progress says why the point failed and how to rerun it; the command runs as printed,
  // from any directory, and fails the same way.
  EXPECT_NE(r.err.find("FAILED in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  stage1.clear_block_pixels: must hold whole tiles"), std::string::npos)
      << r.err;
  const std::string rerun =
      std::string(HSVSIM_BINARY) + " sweep " + spec + " --out " + out + " --point 0";
  EXPECT_NE(r.err.find("  rerun: " + rerun + "\n"), std::string::npos) << r.err;
  EXPECT_NE(status.out.find("    rerun: " + rerun + "\n"), std::string::npos) << status.out;
  EXPECT_EQ(hsvsim::test::runShell("cd / && " + rerun).exit_code, 2);
}

// Whether any process has `text` in its command line.
bool processMentions(const std::string& text) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string cmdline = slurp(entry.path() / "cmdline");
    if (cmdline.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(SweepCli, TerminatedSweepStopsItsPointsAndResumeFinishesIt) {
  const fs::path dir = scratch("terminated");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "knights", "frames": "0..7", "resolution": "1280x1024"}],
    "algorithms": ["h"],
    "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 2048, 4096]}]})");
  const fs::path out = dir / "out";
  const std::string pid_file = (dir / "pid").string();
  ASSERT_EQ(
      std::system(("(" + std::string(HSVSIM_BINARY) + " sweep " + spec + " --out " + out.string() +
                   " > " + (dir / "stdout").string() + " 2>&1 & echo $! > " + pid_file + ")")
                      .c_str()),
      0);
  const auto wait_until = [](const std::function<bool()>& condition) {
    for (int i = 0; i < 600 && !condition(); ++i) ::usleep(100000);
    return condition();
  };
  // Terminate the sweep once its first point is done and its second runs.
  ASSERT_TRUE(wait_until([&] { return fs::exists(out / "sweep.json"); }));
  const auto index = nlohmann::json::parse(slurp(out / "sweep.json"));
  const fs::path first = out / "points" / index["points"][0]["id"].get<std::string>();
  const fs::path second = out / "points" / index["points"][1]["id"].get<std::string>();
  ASSERT_TRUE(wait_until([&] { return fs::exists(first / "point.json"); }));
  ASSERT_TRUE(wait_until([&] { return fs::exists(second / "status.json"); }));
  const pid_t driver = std::stoi(slurp(pid_file));
  ASSERT_EQ(::kill(driver, SIGTERM), 0);
  ASSERT_TRUE(wait_until([&] { return ::kill(driver, 0) != 0; }));
  EXPECT_FALSE(processMentions(out.string())) << "a point outlived its sweep";
  EXPECT_EQ(nlohmann::json::parse(slurp(first / "point.json"))["status"], "done");
  const auto marker = nlohmann::json::parse(slurp(second / "point.json"));
  EXPECT_EQ(marker["status"], "failed");
  EXPECT_EQ(marker["error"], "interrupted: the sweep received signal 15");
  const CliResult status = runHsvsim("sweep --status " + out.string());
  EXPECT_EQ(status.exit_code, 1);
  EXPECT_NE(status.out.find("3 points, 1 done, 1 failed, 1 not run"), std::string::npos)
      << status.out;
  EXPECT_NE(slurp(dir / "stdout").find("sweep stopped by signal 15"), std::string::npos);
  // --resume runs the interrupted point and the one never started, not the finished one.
  const CliResult resumed = runHsvsim("sweep " + spec + " --resume --out " + out.string());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("1 point(s) already done with the same inputs"), std::string::npos)
      << resumed.err;
  EXPECT_NE(resumed.out.find("3 points, 2 run, 0 failed"), std::string::npos) << resumed.out;
  EXPECT_NE(runHsvsim("sweep --status " + out.string()).out.find("3 points, 3 done"),
            std::string::npos);
}

TEST(SweepCli, BadSpecRunsNothingAndNamesTheKey) {
  const fs::path dir = scratch("badspec");
  const std::string spec = writeSpec(dir, R"({"scenes": ["simple"], "axes": [{"key": "x"}]})");
  const CliResult r = runHsvsim("sweep " + spec + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(spec + ": axes[0]: needs key and values"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(runHsvsim("sweep").exit_code, 2);
  EXPECT_EQ(
      runHsvsim("sweep " + spec + " --out " + (dir / "none").string() + " --point 0").exit_code, 2);
  EXPECT_EQ(runHsvsim("sweep " + spec + " --launcher cloud").exit_code, 2);
}

TEST(SweepCli, OnATerminalProgressIsOneLineWithWhatIsLeft) {
  const fs::path dir = scratch("sweep-terminal");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["h"],
    "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 2048, 4096]}]})");
  const std::string shown = runOnTerminal({"sweep", spec, "--out", (dir / "out").string()});
  for (const char* step : {"\rhsvsim: sweep 1 of 3 done, 0 running, 0 failed, ",
                           "\rhsvsim: sweep 2 of 3 done, 0 running, 0 failed, ",
                           "\rhsvsim: sweep 3 of 3 done, 0 running, 0 failed, "}) {
    EXPECT_NE(shown.find(step), std::string::npos) << step << " in:\n" << shown;
  }
  EXPECT_NE(shown.find(" s elapsed, about 0.0 s left"), std::string::npos) << shown;
  EXPECT_EQ(shown.find("sweep point 0 ("), std::string::npos) << "no per-point lines: " << shown;
  // Not on a terminal: one plain line per point.
  const CliResult plain = runHsvsim("sweep " + spec + " --out " + (dir / "plain").string());
  EXPECT_EQ(plain.err.find('\r'), std::string::npos);
  EXPECT_NE(plain.err.find("hsvsim: sweep point 2 (simple, cache.psv.size_bytes=4096) done in "),
            std::string::npos)
      << plain.err;
}

TEST(SweepCli, AnAlgorithmAxisFillsTheAlgorithmColumnOnce) {
  const fs::path dir = scratch("sweep-algorithm-axis");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "axes": [{"key": "algorithm", "values": ["bf", "h"]}]})");
  ASSERT_EQ(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()).exit_code, 0);
  const auto rows = lines(slurp(dir / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(
      rows[0].rfind("point,id,status,exit_code,scene,frames,resolution,timing,algorithm,frame,", 0),
      0u)
      << rows[0];
  EXPECT_NE(rows[2].find(",simple,0..0,64x48,lt,h,0,1,"), std::string::npos) << rows[2];
}

TEST(SweepCli, SlurmLauncherWithoutSbatchSaysSoAndRunsNothing) {
  const fs::path dir = scratch("sweep-no-sbatch");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const CliResult r =
      runHsvsim("sweep " + spec + " --launcher slurm --out " + (dir / "out").string(), "",
                "PATH=/nonexistent");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sbatch: cannot start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs Slurm's sbatch on PATH"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "slurm" / "job.json"));
}

TEST(SweepCli, SlurmOptionsNeedTheSlurmLauncher) {
  const fs::path dir = scratch("sweep-slurm-options");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const CliResult r =
      runHsvsim("sweep " + spec + " --partition gpu --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("need --launcher slurm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
