#pragma once
// `hsvsim sweep` (docs/exploration.md): every point of a sweep specification through the TLM
// model, each in its own process and directory, named by the content of its inputs, with
// resume, failures recorded per point, progress, and results.csv over all points.

#include <cstddef>
#include <string>

namespace hsvsim::testbench {

struct SweepCommandOptions {
  std::string spec;        // the specification (JSON)
  std::string out_dir;     // empty: out/<spec's name>
  unsigned jobs = 1;       // points run at once
  bool resume = false;     // skip points already done with the same inputs
  bool has_point = false;  // run one point of the spec in this process (--point K)
  std::size_t point = 0;
  std::string status_dir;  // --status DIR: report a sweep's state and run nothing
};

int runSweepCommand(const SweepCommandOptions& options);

}  // namespace hsvsim::testbench
