#pragma once
// The bottleneck study's reruns (`hsvsim run --bottleneck`, a sweep spec's "bottleneck"):
// the run's frames once per resource of sweep/perturbations.h, each resource twice as good,
// each rerun a child process `hsvsim run` in <out>/bottleneck/<resource>/ from the run's own
// config.json, at most `jobs` at once; their frame times come back from their stats.json.

#include <vector>

#include "golden/algorithm.h"
#include "report/bottleneck.h"
#include "testbench/frame_source.h"

namespace hsvsim::sweep {

struct BottleneckStudyOptions {
  testbench::InputOptions input;
  std::vector<golden::Algorithm> algorithms;
  unsigned jobs = 1;   // reruns at once
  bool quiet = false;  // no progress on stderr
};

// The reruns of a run whose output directory (holding its config.json) is `out_dir`. A
// termination signal stops them (the running ones are ended) and is returned in the study.
// Throws std::runtime_error when a rerun cannot be started.
report::BottleneckStudy runBottleneckStudy(const BottleneckStudyOptions& options,
                                           const config::PipelineConfig& config,
                                           const std::string& out_dir);

// runBottleneckStudy with `options`, as report::TlmSessionOptions::bottleneck calls it.
report::BottleneckStudyRunner bottleneckStudyRunner(BottleneckStudyOptions options);

}  // namespace hsvsim::sweep
