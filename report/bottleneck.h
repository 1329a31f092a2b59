#pragma once
// What bounds a run, found by perturbation (docs/exploration.md, "What bounds a frame"): the
// frames rerun with each resource made twice as good in turn, each rerun's frame times
// against the run's own. The resource whose doubling speeds the frames up most is what
// bounds them; the report's "bound by" then names it, with the unit-activity heuristic
// (report/tlm_report.h) kept as a detail. The reruns are made by a runner the command gives
// (sweep/bottleneck_study.h runs them as child processes); this part turns their frame
// times into speedups, statistics and the report's table.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "config/pipeline_config.h"
#include "report/stats_writer.h"
#include "testbench/tlm_run.h"

namespace hsvsim::report {

// One resource made twice as good, as its rerun measured the frames.
struct PerturbedRun {
  std::string resource;  // "psv_cache"
  std::string what;      // "the PSV cache's capacity"
  std::string settings;  // "cache.psv.size_bytes=4096"
  // Per algorithm key ("h"): each frame's simulated time (ns), in the run's order.
  std::map<std::string, std::vector<double>> frame_ns;
  std::string not_measured;  // why there are no frame times: not applicable, or the rerun failed
  bool mismatch = false;     // the rerun was not bit-exact against golden
};

struct BottleneckStudy {
  std::vector<PerturbedRun> runs;
  int stopped_by_signal = 0;  // a termination signal that stopped the reruns, 0 when none did
};

// Makes the reruns of a run with `config` whose output directory is `out_dir`.
using BottleneckStudyRunner = std::function<BottleneckStudy(const config::PipelineConfig& config,
                                                            const std::string& out_dir)>;

// A resource's speedup: the run's frame time over the rerun's, per frame and over the frames.
struct ResourceSpeedup {
  const PerturbedRun* run = nullptr;
  std::vector<double> per_frame;
  double total = 0;
};

// Below this speedup no resource is said to bound the frames.
inline constexpr double kSignificantSpeedup = 1.01;

// Every measured resource's speedup for one algorithm of the run, largest first (equal
// ones in the study's order).
std::vector<ResourceSpeedup> speedupsOf(const testbench::TlmAlgorithmRun& run,
                                        const std::vector<PerturbedRun>& study);

// "bottleneck.<resource>" per resource, in the study's order: the speedups as statistics
// (stats.json, results.csv).
std::vector<RunStatistic> bottleneckStatistics(const testbench::TlmAlgorithmRun& run,
                                               const std::vector<PerturbedRun>& study);

// The resource that bounds the run, "none" when no speedup reaches kSignificantSpeedup, and
// what its speedup was.
struct PerturbationBound {
  std::string resource;
  std::string detail;
};
PerturbationBound perturbationBound(const std::vector<ResourceSpeedup>& speedups);

// The report's table: a row per resource (largest speedup of any algorithm first), a
// column per algorithm, then the resources not measured and why.
std::string formatBottleneckTable(const testbench::TlmRun& run,
                                  const std::vector<PerturbedRun>& study);

}  // namespace hsvsim::report
