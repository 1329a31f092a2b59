// The one progress line (testbench/progress_line.h) of run, golden and verify on a terminal:
// what is done of what, the time elapsed and the time left, rewritten in place; and nothing
// of it with --quiet. The sweep's line is checked by sweep_cli_test.

#include <gtest/gtest.h>

#include <string>

#include "support/cli_runner.h"
#include "support/terminal_runner.h"

namespace hsvsim::test {
namespace {

// Every step in `shown`, each a progress line's start, and the line's ending with the time
// left at the last step.
void expectProgress(const std::string& shown, const std::vector<std::string>& steps) {
  for (const std::string& step : steps) {
    EXPECT_NE(shown.find("\rhsvsim: " + step + ", "), std::string::npos) << step << " in:\n"
                                                                         << shown;
  }
  EXPECT_NE(shown.find(" s elapsed, about 0.0 s left"), std::string::npos) << shown;
}

TEST(ProgressCli, RunCountsFramesWithTheTimeLeft) {
  const auto dir = scratch("run");
  const std::string shown =
      runOnTerminal({"run", "--scene", "simple", "--frames", "0..1", "--resolution", "64x48",
                     "--algorithm", "bf,h", "--no-images", "--out", dir.string()});
  expectProgress(shown, {"frame 1 of 2", "frame 2 of 2"});
  const std::string quiet =
      runOnTerminal({"run", "--scene", "simple", "--frames", "0..1", "--resolution", "64x48",
                     "--no-images", "--quiet", "--out", dir.string()});
  EXPECT_EQ(quiet.find("elapsed"), std::string::npos) << quiet;
}

TEST(ProgressCli, GoldenCountsFramesWithTheTimeLeft) {
  const auto dir = scratch("golden");
  const std::string shown =
      runOnTerminal({"golden", "--scene", "simple", "--frames", "0..2", "--resolution", "64x48",
                     "--no-images", "--out", dir.string()});
  expectProgress(shown, {"frame 1 of 3", "frame 2 of 3", "frame 3 of 3"});
  const std::string quiet =
      runOnTerminal({"golden", "--scene", "simple", "--frames", "0..2", "--resolution", "64x48",
                     "--no-images", "--quiet", "--out", dir.string()});
  EXPECT_EQ(quiet.find("elapsed"), std::string::npos) << quiet;
}

TEST(ProgressCli, VerifyCountsSeedsWithTheTimeLeft) {
  const auto dir = scratch("verify");
  const std::string shown =
      runOnTerminal({"verify", "--seeds", "1..2", "--algorithm", "h", "--out", dir.string()});
  expectProgress(shown, {"verify 1 of 2 seeds, 0 failed", "verify 2 of 2 seeds, 0 failed"});
}

}  // namespace
}  // namespace hsvsim::test
