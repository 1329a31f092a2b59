// `hsvsim sweep --launcher slurm` against a real single-node Slurm, started and stopped by
// scripts/local-slurm.sh: the job array's results equal a local run of the same spec byte
// for byte, a failing point is recorded by its task, and a cancelled task gets its marker
// from the job script. Skipped, saying why, only where the daemons cannot start.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::runHsvsim;
using hsvsim::test::runShell;
using hsvsim::test::scratch;
using hsvsim::test::slurp;
using hsvsim::test::writeSpec;

class SlurmSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    state_ = scratch("slurm-state");
    // CTest runs each test in its own process, perhaps at once: each its own cluster and ports.
    const std::string port = std::to_string(20000 + ::getpid() % 10000 * 2);
    const CliResult start =
        runShell("HSVSIM_SLURM_PORT=" + port + " " + kScript + " start " + state_.string());
    started_ = start.exit_code == 0;
    if (!started_) {
      why_not_ = start.out + start.err;
      return;
    }
    ::setenv("SLURM_CONF", (state_ / "slurm.conf").c_str(), 1);
  }
  static void TearDownTestSuite() { runShell(kScript + " stop " + state_.string()); }
  void SetUp() override {
    if (!started_) GTEST_SKIP() << "no local Slurm (scripts/local-slurm.sh start): " << why_not_;
  }

  // Polls --status until no point is left unrun; false after two minutes.
  static bool waitForSweep(const std::string& out) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (std::chrono::steady_clock::now() < deadline) {
      if (runHsvsim("sweep --status " + out).out.find(" 0 not run") != std::string::npos) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return false;
  }

  static inline const std::string kScript =
      std::string(HSVSIM_SOURCE_DIR) + "/scripts/local-slurm.sh";
  static inline fs::path state_;
  static inline bool started_ = false;
  static inline std::string why_not_;
};

// Four points, two of them failing on a rule between keys.
const char* kFourPoints = R"({
  "scenes": [{"scene": "simple", "frames": "0..1", "resolution": "96x64"}],
  "algorithms": ["bf", "h"],
  "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 4096]},
           {"key": "stage1.clear_block_pixels", "values": [32, 4]}]})";

TEST_F(SlurmSweep, JobArrayResultsEqualALocalRunByteForByte) {
  const fs::path dir = scratch("slurm-sweep");
  const std::string spec = writeSpec(dir, kFourPoints);
  const std::string local = (dir / "local").string(), slurm = (dir / "slurm").string();
  ASSERT_EQ(runHsvsim("sweep " + spec + " -j 2 --out " + local).exit_code, 1);

  const CliResult submitted =
      runHsvsim("sweep " + spec + " --launcher slurm -j 2 --time 10 --out " + slurm);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  EXPECT_TRUE(
      std::regex_search(submitted.out, std::regex("4 point\\(s\\) submitted as Slurm job [0-9]+")))
      << submitted.out;
  const std::string script = slurp(fs::path(slurm) / "slurm" / "job.sh");
  EXPECT_NE(script.find("#SBATCH --array=0-3%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=10\n"), std::string::npos) << script;
  ASSERT_TRUE(waitForSweep(slurm)) << runHsvsim("sweep --status " + slurm).out;

  const CliResult collected = runHsvsim("sweep --collect " + slurm);
  EXPECT_EQ(collected.exit_code, 1) << "a point failed, so the sweep did";
  EXPECT_NE(collected.out.find("4 points, 2 done, 2 failed, 0 not run"), std::string::npos)
      << collected.out;
  EXPECT_NE(
      collected.out.find("stage1.clear_block_pixels=4): stage1.clear_block_pixels: must hold"),
      std::string::npos)
      << collected.out;
  EXPECT_EQ(slurp(fs::path(slurm) / "results.csv"), slurp(fs::path(local) / "results.csv"));

  const CliResult resumed =
      runHsvsim("sweep " + spec + " --launcher slurm --resume --out " + slurm);
  EXPECT_NE(resumed.out.find("2 point(s) submitted"), std::string::npos)
      << "only the failed points go again: " << resumed.out << resumed.err;
  ASSERT_TRUE(waitForSweep(slurm));
}

TEST_F(SlurmSweep, ACancelledTaskIsRecordedAsFailedByItsJobScript) {
  const fs::path dir = scratch("slurm-cancel");
  const std::string spec = writeSpec(dir, R"({
    "scenes": [{"scene": "knights", "frames": "0..7", "resolution": "2048x2048"}],
    "algorithms": ["bf"]})");
  const std::string out = (dir / "out").string();
  const CliResult submitted = runHsvsim("sweep " + spec + " --launcher slurm --out " + out);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  std::smatch job;
  ASSERT_TRUE(std::regex_search(submitted.out, job, std::regex("Slurm job ([0-9]+)")));
  const auto index = nlohmann::json::parse(slurp(fs::path(out) / "sweep.json"));
  const fs::path point = fs::path(out) / "points" / index["points"][0]["id"].get<std::string>();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!fs::exists(point / "status.json") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(point / "status.json")) << "the point never started";
  ASSERT_EQ(runShell("scancel " + job[1].str()).exit_code, 0);
  ASSERT_TRUE(waitForSweep(out));
  const auto marker = nlohmann::json::parse(slurp(point / "point.json"));
  EXPECT_EQ(marker["status"], "failed");
  EXPECT_EQ(marker["exit_code"], -1);
  EXPECT_EQ(marker["error"], "killed by signal 15 (Slurm ended the task: time limit or scancel)");
  // The job script's marker carries the stamp of the hsvsim that wrote the script.
  const std::string version = runHsvsim("--version").out;
  EXPECT_NE(version.find("hsvsim " + marker["hsvsim"]["version"].get<std::string>() + " (commit " +
                         marker["hsvsim"]["commit"].get<std::string>() + ","),
            std::string::npos)
      << version;
  EXPECT_EQ(runHsvsim("sweep --status " + out).exit_code, 1);
}

}  // namespace
