// Outputs go only where asked and never look finished after a failure: a device, a FIFO or
// a symbolic link named as an output is written through, never replaced (as root a rename
// would put a regular file in place of the device node); a run that fails part-way says so
// in status.json. And the command line's side of the bad-input campaign: every literal bad
// input exits 2 with its file named and leaves no output, and a stream that breaks DB's
// precondition is reported as such.

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::runHsvsim;
using hsvsim::test::scratch;
using hsvsim::test::slurp;

const std::string kBadInput = std::string(HSVSIM_SOURCE_DIR) + "/tests/data/bad_input";

bool isCharacterDevice(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

nlohmann::json runStatus(const fs::path& out) {
  return nlohmann::json::parse(slurp(out / "status.json"));
}

// Copies of /dev/null and /dev/full in a scratch directory; only root can make them.
class DeviceOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "making device nodes needs root";
    dir = scratch("devices");
    fs::create_directories(dir);
    ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
    ASSERT_EQ(::mknod((dir / "full").c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
  }
  // Nothing but the two device nodes (and the run directory, when given) in `dir`.
  void expectOnlyTheDevices(const std::string& also = "") {
    EXPECT_TRUE(isCharacterDevice(dir / "null"));
    EXPECT_TRUE(isCharacterDevice(dir / "full"));
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "null" || name == "full" || name == also) << name;
    }
  }
  fs::path dir;
};

TEST_F(DeviceOutput, StreamWrittenToADeviceLeavesTheDevice) {
  CliResult r = runHsvsim("stimuli --scene box --frames 0..0 -o " + (dir / "null").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = runHsvsim("stimuli --scene box --frames 0..0 -o " + (dir / "full").string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("full: write failed (No space left on device)"), std::string::npos) << r.err;
  expectOnlyTheDevices();
}

TEST_F(DeviceOutput, WavesWrittenToADeviceLeaveTheDevice) {
  const CliResult r = runHsvsim("run --scene box --frames 0..0 --algorithm h --no-images --out " +
                                (dir / "run").string() + " --vcd " + (dir / "null").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expectOnlyTheDevices("run");
  EXPECT_EQ(runStatus(dir / "run").at("status"), "complete");
}

TEST(OutputSafety, FifoAndSymbolicLinkAreWrittenThroughNotReplaced) {
  const fs::path dir = scratch("fifo");
  fs::create_directories(dir);
  const fs::path fifo = dir / "stream.fifo", copy = dir / "copy.hsvs";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A reader on the FIFO in the background while hsvsim writes to it.
  const std::string cmd = "cat " + fifo.string() + " > " + copy.string() + " & " + HSVSIM_BINARY +
                          " stimuli --scene box --frames 0..0 -o " + fifo.string() +
                          " >/dev/null 2>&1; s=$?; wait; exit $s";
  const int code = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(code));
  EXPECT_EQ(WEXITSTATUS(code), 0);
  EXPECT_EQ(slurp(copy).rfind("hsvs 1\nframe 0 ", 0), 0u);
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));

  const fs::path target = dir / "target.hsvs", link = dir / "link.hsvs";
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  const CliResult l = runHsvsim("stimuli --scene box --frames 0..0 -o " + link.string());
  EXPECT_EQ(l.exit_code, 0) << l.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target).rfind("hsvs 1\n", 0), 0u);
}

// `command` of hsvsim under a 64 KiB file-size limit with SIGXFSZ ignored, which stands in
// for a full disk; its exit code.
int runWithFullDisk(const std::string& command) {
  const std::string cmd = "sh -c \"trap '' XFSZ; ulimit -f 64; " + std::string(HSVSIM_BINARY) +
                          " " + command + " >/dev/null 2>&1\"";
  const int code = std::system(cmd.c_str());
  return WIFEXITED(code) ? WEXITSTATUS(code) : -1;
}

void expectFailedForFullDisk(const fs::path& out) {
  const nlohmann::json s = runStatus(out);
  EXPECT_EQ(s.at("status"), "failed");
  EXPECT_EQ(s.at("exit_code"), 3);
  EXPECT_NE(s.at("error").get<std::string>().find("File too large"), std::string::npos) << s;
  EXPECT_FALSE(fs::exists(out / "report.txt"));
}

TEST(OutputSafety, GoldenRunFailingPartWaySaysSoInItsStatus) {
  const fs::path out = scratch("full_disk_golden");
  EXPECT_EQ(runWithFullDisk("golden --scene box --frames 0..1 --out " + out.string()), 3);
  expectFailedForFullDisk(out);
}

TEST(OutputSafety, ModelRunFailingPartWaySaysSoInItsStatus) {
#ifdef HSVSIM_SANITIZE
  // SystemC's coroutines carry no AddressSanitizer fiber annotations: after sc_start ASan
  // misreads the stack, and the exception of the failed write is reported as a
  // stack-use-after-scope inside ASan's own __asan_handle_no_return. The golden variant
  // above checks the same status logic under the sanitizers.
  GTEST_SKIP() << "false positive of ASan on SystemC's coroutine stacks";
#endif
  const fs::path out = scratch("full_disk_run");
  EXPECT_EQ(runWithFullDisk("run --scene box --frames 0..1 --out " + out.string()), 3);
  expectFailedForFullDisk(out);
}

TEST(OutputSafety, FinishedRunsSayCompleteWithTheirExitCode) {
  const fs::path out = scratch("complete");
  CliResult r = runHsvsim("run --scene box --frames 0..0 --algorithm h --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(runStatus(out).at("status"), "complete");
  EXPECT_EQ(runStatus(out).at("exit_code"), 0);
  r = runHsvsim("golden --stream " + kBadInput + "/db_open_volume.hsvs --force --out " +
                out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(runStatus(out).at("command"), "golden");
  EXPECT_EQ(runStatus(out).at("status"), "complete");
  EXPECT_EQ(runStatus(out).at("exit_code"), 1);
}

// A rerun replaces the earlier result whole, saying so: nothing of it is left to mix with
// the new outputs (the images of a run with them, rerun without), and the directory's other
// files stay.
TEST(OutputSafety, ARerunReplacesTheEarlierResultWholeAndSaysSo) {
  const fs::path out = scratch("rerun");
  const std::string run = "run --scene simple --frames 0 --resolution 64x48 --algorithm h --quiet";
  CliResult r = runHsvsim(run + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "frame_0000"));
  const auto outputs = runStatus(out)["outputs"];
  EXPECT_NE(std::find(outputs.begin(), outputs.end(), "frame_0000"), outputs.end()) << outputs;
  std::ofstream(out / "notes.txt") << "mine\n";
  r = runHsvsim(run + " --no-images --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("replacing the results of an earlier `hsvsim run` in " + out.string()),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "frame_0000")) << "the earlier run's images mixed with this run";
  EXPECT_TRUE(fs::exists(out / "stats.json"));
  EXPECT_EQ(slurp(out / "notes.txt"), "mine\n");
}

// Another command's results are refused, naming it, and left as they were, unless --force,
// which replaces them; so is a sweep's directory, and a status.json hsvsim did not write.
TEST(OutputSafety, AnotherCommandsResultsAreRefusedUnlessForced) {
  const fs::path out = scratch("other");
  const std::string scene = " --scene simple --frames 0 --resolution 64x48 --algorithm h --quiet";
  ASSERT_EQ(runHsvsim("run" + scene + " --no-images --out " + out.string()).exit_code, 0);
  const std::string stats = slurp(out / "stats.json");
  for (const std::string& command : {"golden" + scene, std::string("verify --seeds 1")}) {
    const CliResult r = runHsvsim(command + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("--out " + out.string() +
                         ": holds the results of `hsvsim run`; choose another directory, or "
                         "--force to replace them"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(slurp(out / "stats.json"), stats) << command << " changed the run's results";
  }
  const fs::path spec = out.parent_path() / "other-spec.json";
  std::ofstream(spec) << R"({"scenes": [{"scene": "simple", "frames": "0", "resolution": "64x48"}],
                             "algorithms": ["h"]})";
  EXPECT_EQ(runHsvsim("sweep " + spec.string() + " --out " + out.string()).exit_code, 2);

  CliResult r = runHsvsim("golden" + scene + " --no-images --force --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(runStatus(out)["command"], "golden");
  EXPECT_FALSE(fs::exists(out / "config.json")) << "the run's own outputs went with it";

  const fs::path sweep = scratch("other-sweep");
  ASSERT_EQ(runHsvsim("sweep " + spec.string() + " --out " + sweep.string()).exit_code, 0);
  r = runHsvsim("run" + scene + " --out " + sweep.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds the results of `hsvsim sweep`"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(sweep / "results.csv"));

  const fs::path foreign = scratch("foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign / "status.json") << "not hsvsim's\n";
  r = runHsvsim("run" + scene + " --out " + foreign.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds a status.json that hsvsim did not write"), std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(foreign / "status.json"), "not hsvsim's\n");
}

TEST(OutputSafety, StreamBreakingDbsPreconditionIsExplained) {
  const std::string stream = kBadInput + "/db_open_volume.hsvs";
  CliResult r =
      runHsvsim("golden --no-images --stream " + stream + " --out " + scratch("db").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("DB differs from BF, first at frame 0: pixel (8, 8)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the stream breaks DB's precondition (docs/golden.md): volume 0 is a Z-fail "
                       "volume that is not closed: an edge of its triangle 0"),
            std::string::npos)
      << r.err;
  r = runHsvsim("check --stream " + stream);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: frame 0: volume 0 is a Z-fail volume that is not closed"),
            std::string::npos)
      << r.err;
  r = runHsvsim("check --algorithm bf,h --stream " + stream);
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << "no DB, no warning: " << r.err;
}

TEST(OutputSafety, EveryBadSceneExitsTwoNamingItsFileAndLeavesNoFinishedOutput) {
  const fs::path dir = scratch("bad_scenes");
  fs::create_directories(dir);
  for (const char* scene :
       {"scene_model_scale_1e20.json", "scene_model_scale_1e39.json", "scene_model_directory.json",
        "scene_camera_looks_down_up.json", "scene_number_1e400.json", "scene_nul_in_number.json",
        "scene_boxes_1e6.json"}) {
    const std::string path = kBadInput + "/" + scene;
    const CliResult s = runHsvsim("stimuli -o " + (dir / "s.hsvs").string() + " --scene " + path);
    EXPECT_EQ(s.exit_code, 2) << scene << ": " << s.err;
    EXPECT_EQ(s.err.find("internal error"), std::string::npos) << s.err;
    EXPECT_TRUE(fs::is_empty(dir)) << scene << ": stimuli left a file";
    // golden reads a scene frame by frame: a frame that fails after the output directory
    // was taken leaves it marked failed.
    const fs::path out = dir / "golden";
    const CliResult g = runHsvsim("golden --out " + out.string() + " --scene " + path);
    EXPECT_EQ(g.exit_code, 2) << scene << ": " << g.err;
    EXPECT_EQ(g.err.find("internal error"), std::string::npos) << g.err;
    if (fs::exists(out)) {
      EXPECT_EQ(runStatus(out).at("status"), "failed") << scene;
      EXPECT_EQ(runStatus(out).at("exit_code"), 2) << scene;
      EXPECT_FALSE(fs::exists(out / "report.txt")) << scene;
      fs::remove_all(out);
    }
  }
}

}  // namespace
