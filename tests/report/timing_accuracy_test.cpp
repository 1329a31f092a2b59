// The report's line under "Simulated time per frame": each timing mode and scheduler names
// itself and where its times stand against the reference (approximately timed, fr-fcfs).

#include <gtest/gtest.h>

#include "report/timing_accuracy.h"

namespace hsvsim::report {
namespace {

std::string noteFor(config::TimingMode mode, config::DramScheduler scheduler) {
  config::PipelineConfig c;
  c.pipeline.timing = mode;
  c.memory.dram.scheduler = scheduler;
  return timingAccuracyNote(c);
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

TEST(TimingAccuracy, TheReferenceSaysItIsTheReference) {
  const std::string note =
      noteFor(config::TimingMode::ApproximatelyTimed, config::DramScheduler::FrFcfs);
  EXPECT_EQ(note,
            "Times: approximately timed (pipeline.timing=at, dram.scheduler=fr-fcfs), the "
            "reference for time.");
}

TEST(TimingAccuracy, ApproximatelyTimedFcfsNamesTheReferencesScheduler) {
  const std::string note =
      noteFor(config::TimingMode::ApproximatelyTimed, config::DramScheduler::Fcfs);
  EXPECT_TRUE(
      startsWith(note, "Times: approximately timed (pipeline.timing=at, dram.scheduler=fcfs)"))
      << note;
  EXPECT_NE(note.find("the reference for time schedules fr-fcfs"), std::string::npos) << note;
}

TEST(TimingAccuracy, LooselyTimedStatesItsMeasuredDistanceFromTheReference) {
  const std::string note = noteFor(config::TimingMode::LooselyTimed, config::DramScheduler::FrFcfs);
  EXPECT_TRUE(startsWith(note, "Times: loosely timed (pipeline.timing=lt)")) << note;
  EXPECT_NE(note.find("within 5% of the reference"), std::string::npos) << note;
  EXPECT_NE(note.find("docs/results.md"), std::string::npos) << note;
}

TEST(TimingAccuracy, LooselyTimedFcfsIsSetAgainstItsOwnSchedulerAndTheReference) {
  const std::string note = noteFor(config::TimingMode::LooselyTimed, config::DramScheduler::Fcfs);
  EXPECT_TRUE(startsWith(note, "Times: loosely timed (pipeline.timing=lt, dram.scheduler=fcfs)"))
      << note;
  EXPECT_NE(note.find("schedules fr-fcfs"), std::string::npos) << note;
  EXPECT_NE(note.find("Against approximately timed fcfs"), std::string::npos) << note;
}

}  // namespace
}  // namespace hsvsim::report
