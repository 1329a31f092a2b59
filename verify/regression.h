#pragma once
// The regression `hsvsim verify` runs (docs/verification.md): constrained-random seeds, each a
// frame and a configuration (verify/verify_case.h) run through the TLM model against the
// golden model in its own process (`hsvsim check`), several at once. A failing seed is
// printed with the command that reproduces it and shrunk to the smallest failing stream,
// written with the scoreboard's report under the output directory.

#include <cstddef>
#include <string>
#include <vector>

#include "golden/algorithm.h"
#include "testbench/frame_source.h"

namespace hsvsim::verify {

struct VerifyOptions {
  testbench::FrameRange seeds;
  std::string config_file;            // JSON; empty: defaults
  std::vector<std::string> settings;  // key=value, over the generator's settings
  std::vector<golden::Algorithm> algorithms{golden::kAllAlgorithms.begin(),
                                            golden::kAllAlgorithms.end()};
  std::vector<std::string> weights;  // name=value over the default weights
  bool force = false;  // replace another command's results in out_dir (report/output_directory.h)
  std::string inject;  // a fault to arm in every run (docs/verification.md)
  unsigned jobs = 1;
  std::string out_dir = "out/verify";
  bool shrink = true;
  std::size_t shrink_runs = 400;  // runs each shrinking may take
  std::size_t max_failures = 10;  // failing seeds after which the regression stops
  bool list_weights = false;
  bool list_faults = false;
  bool list_mutations = false;
  std::string coverage;           // also write the merged coverage here
  std::string coverage_baseline;  // fail when a bin this coverage file hit stays empty
  std::string rtl_coverage;       // the RTL blocks' code coverage, merged, here (and each seed
                                  // runs them in their coverage build)
};

int runVerify(const VerifyOptions& options);

}  // namespace hsvsim::verify
