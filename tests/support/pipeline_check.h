#pragma once
// Runs frames through the TLM model for all four algorithms, in the executable's timing
// mode with the protocol checker on every binding (unless told not to), and checks every
// frame against
// the golden model with the scoreboard: stencil buffer (when compare_stencil), shadow mask,
// and, when compare_counters, every golden counter (in frames without a delay-stream
// overflow, which does more per-pixel work than golden by design).

#include <vector>

#include "config/pipeline_config.h"
#include "golden/algorithm.h"
#include "golden/frame.h"
#include "testbench/tlm_run.h"

namespace hsvsim::test {

// The timing mode ("lt" or "at") of the test executable: defined by the file it is linked
// with, support/timing_lt.cpp or support/timing_at.cpp.
const char* testTimingMode();

testbench::TlmRun runAndCheckAgainstGolden(
    const std::vector<golden::Frame>& frames, const config::PipelineConfig& config,
    bool compare_counters, bool compare_stencil = true,
    const std::vector<golden::Algorithm>& algorithms = {golden::kAllAlgorithms.begin(),
                                                        golden::kAllAlgorithms.end()},
    bool protocol_checks = true);

// Total DRAM bytes (read and written) of one traffic class over a run of one algorithm.
std::uint64_t dramBytes(const testbench::TlmAlgorithmRun& run, mem::TrafficClass traffic);

// A statistic of a module over the run by hierarchical name ("bf.stage2"), 0 when absent
// (testbench::runStatistic).
double statistic(const testbench::TlmRun& run, const std::string& module, const std::string& name);

}  // namespace hsvsim::test
