#pragma once
// `hsvsim sweep` (docs/exploration.md): every point of a sweep specification through the TLM
// model, each in its own process and directory, named by the content of its inputs, with
// resume, failures recorded per point, progress, and results.csv over all points.

#include <cstddef>
#include <string>

#include "sweep/slurm_launcher.h"

namespace hsvsim::sweep {

struct SweepOptions {
  std::string spec;     // the specification (JSON)
  std::string out_dir;  // empty: out/<spec's name>
  unsigned jobs = 0;    // points run at once; 0: one locally, no limit on Slurm
  bool resume = false;  // skip points already done with the same inputs
  bool force = false;   // replace another command's results in the sweep's directory
  bool slurm = false;   // submit the points as a Slurm job array instead of running them
  SlurmOptions slurm_options;
  bool has_point = false;  // run one point of the spec in this process (--point K)
  std::size_t point = 0;
  std::string status_dir;   // --status DIR: report a sweep's state and run nothing
  std::string collect_dir;  // --collect DIR: results.csv from the points' directories
};

int runSweep(const SweepOptions& options);

}  // namespace hsvsim::sweep
