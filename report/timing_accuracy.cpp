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
  return "Times: loosely timed (pipeline.timing=lt), within 5% of the reference\n"
         "  (pipeline.timing=at) on 15 of the 20 Table-1 runs, up to 12% slower where BF and DB\n"
         "  keep the DRAM busy (docs/results.md).";
}

}  // namespace hsvsim::report
