#include "report/timing_accuracy.h"

namespace hsvsim::report {

std::string timingAccuracyNote(const config::PipelineConfig& config) {
  const std::string scheduler =
      config::dramSchedulerNames().at(static_cast<std::size_t>(config.memory.dram.scheduler));
  if (config.pipeline.timing == config::TimingMode::ApproximatelyTimed) {
    return "Times: approximately timed (pipeline.timing=at, dram.scheduler=" + scheduler + ")" +
           (config.memory.dram.scheduler == config::DramScheduler::FrFcfs
                ? ", the reference for time."
                : "; the reference for time schedules fr-fcfs.");
  }
  if (config.memory.dram.scheduler == config::DramScheduler::Fcfs) {
    return "Times: loosely timed (pipeline.timing=lt, dram.scheduler=fcfs); the reference for\n"
           "  time (pipeline.timing=at) schedules fr-fcfs. Against approximately timed fcfs:\n"
           "  within 5% on 16 of the 20 Table-1 runs, up to 9% faster where BF and DB keep the\n"
           "  DRAM busy (docs/results.md).";
  }
  return "Times: loosely timed (pipeline.timing=lt), within 5% of the reference\n"
         "  (pipeline.timing=at) on 19 of the 20 Table-1 runs, 7% slower on powerplant BF,\n"
         "  where the DRAM is busiest (docs/results.md).";
}

}  // namespace hsvsim::report
