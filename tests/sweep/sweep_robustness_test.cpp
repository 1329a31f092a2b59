// Sweeps, their state files and signals against hostile input: each class of defect the
// second bad-input campaign found, with the literal input that once crashed, hung, escaped
// the sweep directory or misled (docs/limits.md, "Sweeps"). Each now exits 2 naming the file
// and the key or field, or ends as a signal at any other moment ends a sweep.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::runHsvsim;
using hsvsim::test::scratch;
using hsvsim::test::slurp;
using hsvsim::test::writeSpec;
using Json = nlohmann::json;

const char* kTwoPoints = R"({
  "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
  "algorithms": ["h"],
  "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 4096]}]})";

// A clean usage error: exit 2, the file named, no "internal error".
void expectUsageError(const CliResult& r, const std::string& file, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("hsvsim: " + file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

// A sweep of kTwoPoints, done, in <dir>/out.
fs::path doneSweep(const std::string& name) {
  const fs::path dir = scratch(name);
  const std::string spec = writeSpec(dir, kTwoPoints);
  const CliResult r = runHsvsim("sweep " + spec + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / "out";
}

Json readJson(const fs::path& p) {
  return Json::parse(slurp(p));
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

fs::path pointDir(const fs::path& out, std::size_t k) {
  return out / "points" / readJson(out / "sweep.json")["points"][k]["id"].get<std::string>();
}

// 1. Spec arithmetic and keys.

TEST(SweepRobustness, ProductPastTwoToThe64IsRefusedNotWrapped) {
  // Seven axes of 1000 values: 10^21 points, which wrapped to 3875820019684212736.
  std::string axes;
  for (const char* key :
       {"pipeline.clock_mhz", "dram.clock_mhz", "setup.cycles_per_triangle", "pipeline.quantum_ns",
        "pipeline.watchdog_us", "z.pixels_per_clock", "stage1.tiles_per_clock"}) {
    std::string values;
    for (int v = 1; v <= 1000; ++v) values += (v > 1 ? "," : "") + std::to_string(v);
    axes += std::string(axes.empty() ? "" : ",") + R"({"key": ")" + key + R"(", "values": [)" +
            values + "]}";
  }
  const fs::path dir = scratch("product");
  const std::string spec = writeSpec(dir, R"({"scenes": ["simple"], "axes": [)" + axes + "]}");
  const CliResult r = runHsvsim("sweep " + spec + " --out " + (dir / "out").string());
  expectUsageError(r, spec, "axes: expand to more than 100000 points (1 x 1000 x 1000");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SweepRobustness, SpecKeysGetTheChecksOfSetKeys) {
  const fs::path dir = scratch("keys");
  std::string deep = "a";
  for (int i = 1; i < 100000; ++i) deep += ".a";
  const struct {
    std::string spec, message;
  } cases[] = {
      // 100,000 dotted parts overflowed the stack.
      {R"({"scenes": ["simple"], "set": {")" + deep + R"(": 1}})",
       "set: a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.... (199999 bytes) is not a "
       "configuration key"},
      // A numeric part under an array grew the process past 3 GB.
      {R"({"scenes": ["simple"], "axes": [{"key": "pipeline.3000000000", "values": [1]}]})",
       "axes[0].values[0]: pipeline.3000000000: unknown key"},
      // "~" and a key below a scalar gave "internal error: [json.exception...]".
      {R"({"scenes": ["simple"], "set": {"a.~": 1}})",
       "set: a.~ is not a configuration key: byte 2 is not a letter, digit, '_' or '.'"},
      {R"({"scenes": ["simple"], "set": {"pipeline.clock_mhz": 1, "pipeline.clock_mhz.x": 2}})",
       "set.pipeline.clock_mhz.x: pipeline.clock_mhz.x: unknown key"},
      {R"({"scenes": ["simple"], "set": {"pipeline.clock_mhz": 0}})",
       "set.pipeline.clock_mhz: pipeline.clock_mhz: must be"},
      {R"({"scenes": ["simple"], "axes": [{"key": "stage1.tile_size", "values": [8]}]})",
       "axes[0].values[0]: stage1.tile_size: moved to frame.tile_size"},
  };
  for (const auto& c : cases) {
    const std::string spec = writeSpec(dir, c.spec);
    expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()), spec,
                     c.message);
  }
  // The same key through --set: the same writer, the same refusal.
  expectUsageError(runHsvsim("config --dump --set 'a.~=1'"), "--set a.~",
                   "byte 2 is not a letter, digit, '_' or '.'");
}

TEST(SweepRobustness, KeyBelowAnArrayOfTheBaseConfigIsRefusedAtOnce) {
  const fs::path dir = scratch("array");
  fs::create_directories(dir);
  writeText(dir / "base.json", R"({"pipeline": []})");
  const std::string spec = writeSpec(dir, R"({"scenes": ["simple"], "config": "base.json",
      "axes": [{"key": "pipeline.clock_mhz", "values": [100]}]})");
  expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()), spec,
                   "axes: pipeline.clock_mhz: pipeline is a value, not a section");
}

TEST(SweepRobustness, MessagesNameTheSpecWhenAStringHoldsANul) {
  const fs::path dir = scratch("nul");
  const struct {
    const char* spec;
    const char* message;
  } cases[] = {
      {R"({"scenes": ["sim\u0000ple"]})", "scenes[0].scene: holds a control character"},
      {R"({"scenes": ["simple"], "set": {"a\u0000b": 1}})", "set: a<U+0000>b is not a"},
      {R"({"scenes": ["simple"], "set": {"dram.preset": "a\u0000b"}})", "not 'a<U+0000>b'"},
      {R"({"scenes": ["simple"], "config": "x\u0000.json"})", "config: holds a control"},
  };
  for (const auto& c : cases) {
    const std::string spec = writeSpec(dir, c.spec);
    expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()), spec,
                     c.message);
  }
}

// Found by sweep_spec_fuzz: a name longer than a path component made std::filesystem throw
// ("internal error: filesystem error: status: File name too long"), in specs and in --scene,
// --config and --stream alike.
TEST(SweepRobustness, NameTooLongForAPathIsNotThere) {
  const std::string name(300, 'K');
  const fs::path dir = scratch("long_name");
  const std::string spec = writeSpec(dir, R"({"scenes": [")" + name + R"("]})");
  expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()),
                   spec + ": point 0: " + name, "no such scene file or built-in scene");
  const std::string out = " --out " + (dir / "run").string();
  expectUsageError(runHsvsim("run --scene " + name + out), name,
                   "no such scene file or built-in scene");
  expectUsageError(runHsvsim("run --config " + name + out), name,
                   "no such configuration file or built-in configuration");
  expectUsageError(runHsvsim("check --stream " + name), name, "cannot open for reading");
}

TEST(SweepRobustness, DuplicateKeysInASpecAreRefused) {
  const fs::path dir = scratch("duplicate");
  const std::string spec =
      writeSpec(dir,
                "{\"scenes\": [\"simple\"],\n \"set\": {\"pipeline.clock_mhz\": 1,\n"
                "  \"pipeline.clock_mhz\": 2}}");
  expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()), spec + ":3:3",
                   "key \"pipeline.clock_mhz\" appears twice in one object");
}

TEST(SweepRobustness, PointsWithTheSameInputsAreRefused) {
  const fs::path dir = scratch("same_inputs");
  const std::string spec = writeSpec(dir, R"({"scenes": ["simple"], "algorithms": ["h"],
      "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 1024]}]})");
  expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()), spec,
                   "points 0 (simple, cache.psv.size_bytes=1024) and 1 (simple, "
                   "cache.psv.size_bytes=1024) have the same inputs");
}

// 2. A point's identity reads its models by the input rules.

TEST(SweepRobustness, ModelBufferThatIsNotARegularFileIsRefusedAtOnce) {
  const fs::path source = fs::path(HSVSIM_SOURCE_DIR) / "stimuli" / "scenes";
  for (const char* kind : {"fifo", "device", "sparse"}) {
    const fs::path dir = scratch(std::string("buffer_") + kind);
    fs::create_directories(dir / "models" / "Box");
    fs::copy_file(source / "models" / "Box" / "Box.gltf", dir / "models" / "Box" / "Box.gltf");
    fs::copy_file(source / "box.json", dir / "box.json");
    const fs::path buffer = dir / "models" / "Box" / "Box0.bin";
    std::string expected;
    if (std::string(kind) == "fifo") {
      ASSERT_EQ(::mkfifo(buffer.c_str(), 0644), 0);
      expected = "is a pipe, not a regular file";
    } else if (std::string(kind) == "device") {
      fs::create_symlink("/dev/zero", buffer);
      expected = "is a device, not a regular file";
    } else {
      std::ofstream(buffer).close();
      fs::resize_file(buffer, 20ull << 30);  // sparse: 20 GB of nothing on disk
      expected = "bytes, above the limit of";
    }
    const std::string spec =
        writeSpec(dir, R"({"scenes": [{"scene": "box.json", "frames": "0", "resolution": "64x48"}],
                 "algorithms": ["h"]})");
    expectUsageError(runHsvsim("sweep " + spec + " --out " + (dir / "out").string()), spec,
                     expected);
    fs::remove(buffer);  // the sparse file's 20 GB are not left to a tool that copies /tmp
  }
}

// 3. State files are input.

TEST(SweepRobustness, IndexWithoutFrameFieldsIsNamedNotReadOutOfBounds) {
  const fs::path out = doneSweep("index_fields");
  Json index = readJson(out / "sweep.json");
  index["points"][1].erase("first_frame");
  writeText(out / "sweep.json", index.dump());
  expectUsageError(runHsvsim("sweep --collect " + out.string()), (out / "sweep.json").string(),
                   "points[1].first_frame: missing");
  index["points"][1]["first_frame"] = "0";
  writeText(out / "sweep.json", index.dump());
  expectUsageError(runHsvsim("sweep --status " + out.string()), (out / "sweep.json").string(),
                   "points[1].first_frame: expected an integer");
}

TEST(SweepRobustness, DamagedStatsOfADonePointAreFoundAndRunAgain) {
  const fs::path dir = scratch("damaged");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const fs::path out = dir / "out";
  ASSERT_EQ(runHsvsim("sweep " + spec + " --out " + out.string()).exit_code, 0);
  const std::string csv = slurp(out / "results.csv");
  const fs::path stats = pointDir(out, 0) / "stats.json";
  const std::string whole = slurp(stats);
  for (const std::string& damage : {std::string("truncated"), std::string("deleted")}) {
    if (damage == "truncated") {
      writeText(stats, whole.substr(0, whole.size() / 2));
    } else {
      fs::remove(stats);
    }
    const CliResult status = runHsvsim("sweep --status " + out.string());
    EXPECT_EQ(status.exit_code, 2) << damage;
    EXPECT_NE(status.out.find("1 damaged"), std::string::npos) << status.out;
    EXPECT_NE(status.out.find("stats.json is "), std::string::npos) << status.out;
    expectUsageError(runHsvsim("sweep --collect " + out.string()),
                     (pointDir(out, 0) / "point.json").string(), "stats_sha256");
    const CliResult resumed = runHsvsim("sweep " + spec + " --out " + out.string() + " --resume");
    EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_NE(resumed.out.find("2 points, 1 run, 0 failed"), std::string::npos) << resumed.out;
    EXPECT_NE(resumed.err.find("point 0 runs again"), std::string::npos) << resumed.err;
    EXPECT_EQ(slurp(out / "results.csv"), csv) << damage;
  }
}

// Rewrites a done point's stats.json and its marker to match, as a careless tool would: the
// fields are still checked.
void editStats(const fs::path& point, const std::function<void(Json&)>& edit) {
  Json stats = readJson(point / "stats.json");
  edit(stats);
  const std::string text = stats.dump();
  writeText(point / "stats.json", text);
  Json marker = readJson(point / "point.json");
  marker["stats_bytes"] = text.size();
  const CliResult sha = hsvsim::test::runShell("sha256sum " + (point / "stats.json").string());
  marker["stats_sha256"] = sha.out.substr(0, 64);
  writeText(point / "point.json", marker.dump());
}

TEST(SweepRobustness, AbsurdCountersAreNamedNotCopied) {
  const fs::path out = doneSweep("absurd");
  const fs::path point = pointDir(out, 1);
  editStats(point, [](Json& stats) {
    stats["algorithms"]["h"]["statistics"]["shadow_pixels_processed"]["per_frame"][0] = -5;
  });
  expectUsageError(runHsvsim("sweep --collect " + out.string()), (point / "stats.json").string(),
                   "algorithms.h.statistics.shadow_pixels_processed.per_frame[0]: expected a "
                   "finite number in 0..1e18");
}

// A statistic's name becomes a results.csv column: one that is not a statistic's kind of
// name, or that is the name of another column, is refused; so is one with fewer frames.
TEST(SweepRobustness, StatisticsThatCannotBeColumnsAreRefused) {
  const fs::path out = doneSweep("columns");
  const fs::path point = pointDir(out, 1);
  const Json original = readJson(point / "stats.json");
  const auto statistic = [&] { return original["algorithms"]["h"]["statistics"]["tiles_lit"]; };
  editStats(point,
            [&](Json& stats) { stats["algorithms"]["h"]["statistics"]["A,b"] = statistic(); });
  expectUsageError(runHsvsim("sweep --collect " + out.string()), (point / "stats.json").string(),
                   "algorithms.h.statistics.A,b: a statistic's name is lower-case letters");
  editStats(point, [&](Json& stats) {
    stats = original;
    stats["algorithms"]["h"]["statistics"]["error"] = statistic();
  });
  expectUsageError(runHsvsim("sweep --collect " + out.string()), out.string(),
                   "the statistic error has the name of another column of results.csv");
  editStats(point, [&](Json& stats) {
    stats = original;
    Json& lit = stats["algorithms"]["h"]["statistics"]["tiles_lit"];
    lit["per_frame"].push_back(1);
  });
  expectUsageError(runHsvsim("sweep --collect " + out.string()), (point / "stats.json").string(),
                   "tiles_lit.per_frame: 2 frames where frames lists 1");
  EXPECT_FALSE(fs::exists(out / "results.csv.partial"));
}

TEST(SweepRobustness, TimingModeOfAPointIsChecked) {
  const fs::path out = doneSweep("timing");
  const fs::path point = pointDir(out, 0);
  editStats(point, [](Json& stats) { stats["timing"] = "xt"; });
  expectUsageError(runHsvsim("sweep --collect " + out.string()), (point / "stats.json").string(),
                   "timing: expected lt or at");
}

TEST(SweepRobustness, StampOfAPointIsChecked) {
  const fs::path out = doneSweep("stamp");
  const fs::path marker = pointDir(out, 0) / "point.json";
  Json j = readJson(marker);
  j["hsvsim"]["commit"] = 7;
  writeText(marker, j.dump());
  const CliResult status = runHsvsim("sweep --status " + out.string());
  EXPECT_EQ(status.exit_code, 2);
  EXPECT_NE(status.out.find("hsvsim.commit: expected a string"), std::string::npos) << status.out;
}

TEST(SweepRobustness, StateFileThatIsAFifoDoesNotHangStatus) {
  const fs::path out = doneSweep("fifo_marker");
  const fs::path marker = pointDir(out, 0) / "point.json";
  fs::remove(marker);
  ASSERT_EQ(::mkfifo(marker.c_str(), 0644), 0);
  const CliResult r = hsvsim::test::runShell("timeout 20 " + std::string(HSVSIM_BINARY) +
                                             " sweep --status " + out.string());
  EXPECT_EQ(r.exit_code, 2) << "124 is the timeout: --status hung";
  EXPECT_NE(r.out.find("is a pipe, not a regular file"), std::string::npos) << r.out;
  fs::remove(out / "sweep.json");
  ASSERT_EQ(::mkfifo((out / "sweep.json").c_str(), 0644), 0);
  const CliResult index = hsvsim::test::runShell("timeout 20 " + std::string(HSVSIM_BINARY) +
                                                 " sweep --collect " + out.string());
  EXPECT_EQ(index.exit_code, 2);
  EXPECT_NE(index.err.find("sweep.json: is a pipe"), std::string::npos) << index.err;
}

// 4. Nothing escapes the sweep directory.

TEST(SweepRobustness, PointIdThatLeavesTheDirectoryIsRefused) {
  const fs::path dir = scratch("escape");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const fs::path out = dir / "out";
  ASSERT_EQ(runHsvsim("sweep " + spec + " --out " + out.string()).exit_code, 0);
  Json index = readJson(out / "sweep.json");
  index["points"][0]["id"] = "../../x";
  writeText(out / "sweep.json", index.dump());
  expectUsageError(runHsvsim("sweep " + spec + " --out " + out.string() + " --point 0"),
                   (out / "sweep.json").string(), "points[0].id: expected 16 hexadecimal digits");
  EXPECT_FALSE(fs::exists(dir / "x"));
  EXPECT_FALSE(fs::exists(dir.parent_path() / "x"));
}

TEST(SweepRobustness, SlurmOptionsCannotAddACommandToTheJobScript) {
  const fs::path dir = scratch("slurm_options");
  const std::string spec = writeSpec(dir, kTwoPoints);
  const struct {
    const char* option;
    const char* value;
  } cases[] = {{"--time", "10\ntouch /tmp/hsvsim_owned"},
               {"--partition", "debug\ntouch /tmp/hsvsim_owned"},
               {"--mem", "2G;touch"},
               {"--account", "a b"},
               {"--time", "1:2:3:4"},
               {"--mem", "G"}};
  for (const auto& c : cases) {
    const std::string value = std::string("'") + c.value + "'";
    const CliResult r = runHsvsim("sweep " + spec + " --launcher slurm --out " +
                                  (dir / "out").string() + " " + c.option + " " + value);
    EXPECT_EQ(r.exit_code, 2) << c.option << " " << c.value << ": " << r.err;
    EXPECT_NE(r.err.find("hsvsim: " + std::string(c.option) + " '"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "slurm" / "job.sh"));
  }
  const CliResult newline_dir =
      runHsvsim("sweep " + spec + " --launcher slurm --out '" + (dir / "a\nb").string() + "'");
  EXPECT_EQ(newline_dir.exit_code, 2) << newline_dir.err;
  EXPECT_NE(newline_dir.err.find("hsvsim: --out '"), std::string::npos) << newline_dir.err;
}

// 5. Signals at any moment: just after a child was reaped, the moment a signal was lost.

TEST(SweepRobustness, SignalJustAfterAReapEndsTheSweepAsAnyOtherSignal) {
  const fs::path dir = scratch("signal_sweep");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["h"],
    "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 2048, 4096]}]})");
  const fs::path out = dir / "out";
  const CliResult r =
      runHsvsim("sweep " + spec + " --out " + out.string(), "", "HSVSIM_TEST_SIGNAL_AFTER_REAP=15");
  EXPECT_EQ(r.exit_code, 128 + 15) << r.err;
  EXPECT_NE(r.err.find("sweep stopped by signal 15; --resume runs what is not done"),
            std::string::npos)
      << r.err;
  const std::string csv = slurp(out / "results.csv");
  EXPECT_NE(csv.find("\n0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",done,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",not run,"), std::string::npos) << csv;
  const CliResult resumed = runHsvsim("sweep " + spec + " --out " + out.string() + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("3 points, 2 run, 0 failed"), std::string::npos) << resumed.out;
}

// With two at once, the other point (a frame a hundred times larger) is still running when the
// signal comes: it is terminated, and its status.json does not stay "running".
TEST(SweepRobustness, PointsEndedByTheSignalDoNotStayRunning) {
  const fs::path dir = scratch("signal_running");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "knights", "frames": "0"}],
    "algorithms": ["bf", "h"],
    "axes": [{"key": "resolution", "values": ["64x48", "1280x1024"]}]})");
  const fs::path out = dir / "out";
  const CliResult r = runHsvsim("sweep " + spec + " -j 2 --out " + out.string(), "",
                                "HSVSIM_TEST_SIGNAL_AFTER_REAP=15");
  EXPECT_EQ(r.exit_code, 128 + 15) << r.err;
  const Json status = readJson(pointDir(out, 1) / "status.json");
  EXPECT_EQ(status["status"], "failed") << status.dump();
  EXPECT_EQ(status["error"], "interrupted: the sweep received signal 15") << status.dump();
}

TEST(SweepRobustness, SignalJustAfterAReapEndsVerifyAsAnyOtherSignal) {
  const fs::path out = scratch("signal_verify");
  const CliResult r = runHsvsim("verify --seeds 1..4 --algorithm h --out " + out.string(), "",
                                "HSVSIM_TEST_SIGNAL_AFTER_REAP=2");
  EXPECT_EQ(r.exit_code, 128 + 2) << r.err;
  EXPECT_NE(r.err.find("verify stopped by signal 2"), std::string::npos) << r.err;
  const Json status = readJson(out / "status.json");
  EXPECT_EQ(status["status"], "failed");
  EXPECT_EQ(status["exit_code"], 130);
}

// 7. Smaller items.

TEST(SweepRobustness, KilledRerunOfAnotherSpecLeavesNoOldRows) {
  const fs::path out = doneSweep("rerun");
  ASSERT_TRUE(fs::exists(out / "results.csv"));
  const fs::path dir = scratch("rerun_other");
  const std::string other = writeSpec(dir, R"({
    "scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
    "algorithms": ["bf"],
    "axes": [{"key": "cache.z.size_bytes", "values": [4096, 16384]}]})");
  // SIGKILL, which nothing can catch, just after the first point ends.
  const CliResult r =
      runHsvsim("sweep " + other + " --out " + out.string(), "", "HSVSIM_TEST_SIGNAL_AFTER_REAP=9");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "results.csv")) << slurp(out / "results.csv");
}

TEST(SweepRobustness, EveryShapeWeightAtZeroIsAUsageErrorNamingWeight) {
  std::string weights;
  for (const char* shape : {"prism", "infinite", "near_crossing", "tiny", "huge", "degenerate",
                            "edge_aligned", "open", "wrap"}) {
    weights += std::string(" --weight stimulus.") + shape + "=0";
  }
  const fs::path out = scratch("weights");
  const CliResult r = runHsvsim("verify --seeds 1 --out " + out.string() + weights);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("hsvsim: --weight: every volume shape weight"), std::string::npos) << r.err;
}

TEST(SweepRobustness, OptionsThatWouldBeIgnoredAreRefused) {
  const fs::path out = scratch("ignored");
  const std::string run =
      "run --scene simple --frames 0 --resolution 64x48 --algorithm h "
      "--no-images --out " +
      out.string();
  const struct {
    std::string args, message;
  } cases[] = {
      {run + " --trace-csv " + (out / "t.csv").string(),
       "--trace-csv needs --trace-tile or --trace-address"},
      {run + " --vcd-sample 5us", "--vcd-sample needs --vcd"},
      {run + " --triangle-order ''", "--triangle-order : expected"},
      {"sweep x.json -j 0", "--jobs: Value 0 not in range 1 to 4096"},
  };
  for (const auto& c : cases) {
    const CliResult r = runHsvsim(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE((r.err + r.out).find(c.message), std::string::npos) << r.err << r.out;
    EXPECT_LT(r.err.size(), 300u) << r.err;
  }
}

}  // namespace
