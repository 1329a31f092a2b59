// The bottleneck study's arithmetic: a resource's speedup per frame and over the frames, the
// order largest first, what bounds the run (none below the threshold), the statistics and
// the report's table.

#include "report/bottleneck.h"

#include <gtest/gtest.h>

namespace {

using hsvsim::report::PerturbedRun;
using hsvsim::testbench::TlmAlgorithmRun;
using hsvsim::testbench::TlmFrame;
namespace report = hsvsim::report;

// An H run whose frames took `ns` each: pre-pass 10%, shadow pass 60%, lighting 30%.
TlmAlgorithmRun runOf(const std::vector<double>& ns) {
  TlmAlgorithmRun run{hsvsim::golden::Algorithm::Hierarchical, {}, {}};
  double at = 0;
  for (double t : ns) {
    TlmFrame f;
    f.times.begin = sc_core::sc_time(at, sc_core::SC_NS);
    f.times.prepass_end = sc_core::sc_time(at + 0.1 * t, sc_core::SC_NS);
    f.times.shadow_end = sc_core::sc_time(at + 0.7 * t, sc_core::SC_NS);
    f.times.lighting_end = sc_core::sc_time(at + t, sc_core::SC_NS);
    at += t;
    run.frames.push_back(std::move(f));
  }
  return run;
}

PerturbedRun rerun(const std::string& resource, const std::vector<double>& h_ns) {
  return {resource, "the " + resource, resource + ".key=2", {{"h", h_ns}}, {}, false};
}

TEST(Bottleneck, SpeedupIsTheFrameTimeOverTheReruns) {
  const TlmAlgorithmRun run = runOf({1000, 3000});
  const std::vector<PerturbedRun> study{rerun("a", {1000, 3000}), rerun("b", {500, 1500}),
                                        rerun("c", {800, 3000})};
  const auto speedups = report::speedupsOf(run, study);
  ASSERT_EQ(speedups.size(), 3u);
  EXPECT_EQ(speedups[0].run->resource, "b");
  EXPECT_NEAR(speedups[0].total, 2.0, 1e-9);
  EXPECT_EQ(speedups[1].run->resource, "c");
  EXPECT_NEAR(speedups[1].per_frame[0], 1.25, 1e-9);
  EXPECT_NEAR(speedups[1].per_frame[1], 1.0, 1e-9);
  EXPECT_NEAR(speedups[1].total, 4000.0 / 3800.0, 1e-9);
  EXPECT_EQ(speedups[2].run->resource, "a");

  const report::PerturbationBound bound = report::perturbationBound(speedups);
  EXPECT_EQ(bound.resource, "b");
  EXPECT_NE(bound.detail.find("2.000x faster with the b twice as good (b.key=2)"),
            std::string::npos)
      << bound.detail;
}

TEST(Bottleneck, ReRunsWithoutFrameTimesAreLeftOutAndSmallSpeedupsBoundNothing) {
  const TlmAlgorithmRun run = runOf({1000});
  PerturbedRun failed = rerun("failed", {});
  failed.not_measured = "its rerun failed (exit 4): the model stopped";
  PerturbedRun other_frames = rerun("short", {10, 10});
  const std::vector<PerturbedRun> study{rerun("tiny", {995}), failed, other_frames};
  const auto speedups = report::speedupsOf(run, study);
  ASSERT_EQ(speedups.size(), 1u);
  const report::PerturbationBound bound = report::perturbationBound(speedups);
  EXPECT_EQ(bound.resource, "none");
  EXPECT_NE(bound.detail.find("the most, tiny, 1.005x"), std::string::npos) << bound.detail;
  EXPECT_EQ(report::perturbationBound({}).resource, "none");
}

TEST(Bottleneck, StatisticsNameEachResourceInTheStudysOrder) {
  const TlmAlgorithmRun run = runOf({1000, 1000});
  const auto stats =
      report::bottleneckStatistics(run, {rerun("slow", {1000, 1000}), rerun("fast", {500, 250})});
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].name, "bottleneck.slow");
  EXPECT_EQ(stats[1].name, "bottleneck.fast");
  EXPECT_EQ(stats[1].unit, "x");
  ASSERT_EQ(stats[1].per_frame.size(), 2u);
  EXPECT_NEAR(stats[1].per_frame[0], 2.0, 1e-9);
  EXPECT_NEAR(stats[1].per_frame[1], 4.0, 1e-9);
  EXPECT_NEAR(stats[1].total, 2000.0 / 750.0, 1e-9);
  EXPECT_NE(stats[1].description.find("(fast.key=2)"), std::string::npos);
}

TEST(Bottleneck, TableListsTheLargestFirstThenWhatWasNotMeasured) {
  hsvsim::testbench::TlmRun run;
  run.algorithms.push_back(runOf({1000}));
  PerturbedRun floor = rerun("floored", {});
  floor.not_measured = "not applicable: every key of it is at its floor already";
  const std::string table =
      report::formatBottleneckTable(run, {rerun("small", {900}), floor, rerun("big", {500})});
  const auto big = table.find("big"), small = table.find("small");
  ASSERT_NE(big, std::string::npos);
  ASSERT_NE(small, std::string::npos);
  EXPECT_LT(big, small) << table;
  EXPECT_NE(table.find("2.000x"), std::string::npos) << table;
  EXPECT_NE(table.find("Not measured:\n  floored: not applicable"), std::string::npos) << table;
}

}  // namespace
