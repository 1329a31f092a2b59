#pragma once
// The TLM model's Table-1 style report: per algorithm, per-frame averages of the bytes that
// crossed the DRAM socket by traffic class (the paper's bandwidth rows), the pixels of the
// shadow pass, simulated time per frame and pass, what bound the frame, and the verdict
// against the golden model. Also stats.json (report/stats_writer.h) with the verdicts.

#include <string>
#include <vector>

#include "config/pipeline_config.h"
#include "report/bottleneck.h"
#include "testbench/run_scoreboard.h"
#include "testbench/tlm_run.h"

namespace hsvsim::report {

using testbench::AlgorithmVerdict;
using testbench::TlmRun;

struct TlmReportInput {
  std::string source;
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> frame_indices;  // the frames run, by their index in the input
  const config::PipelineConfig* config = nullptr;
  const TlmRun* run = nullptr;
  std::vector<AlgorithmVerdict> verdicts;  // by run->algorithms index
  bool stencil_compared = true;            // false: the verdicts are of the shadow mask alone
  // The bottleneck study's reruns (report/bottleneck.h); null when none was made.
  const std::vector<PerturbedRun>* bottleneck = nullptr;
};

// "bit-exact vs golden", "shadow mask bit-exact vs golden" or "MISMATCH vs golden in n of m
// frames".
std::string verdictText(const AlgorithmVerdict& v, bool stencil_compared);

std::string formatTlmReport(const TlmReportInput& in);
std::string formatTlmCsv(const TlmReportInput& in);
std::string formatTlmStatsJson(const TlmReportInput& in);

// What bound an algorithm's run, from the unit busy longest: "fill" when it mostly
// computed; when it mostly waited for memory, "bandwidth" if the DRAM was saturated (its
// bus at least half busy, or its requests waiting behind each other at least two thirds of
// their time in it) and "memory latency" if not; "stalls" when it mostly waited on its output. The
// detail gives the unit's shares of the time, the DRAM bus's and the requests' wait. "-" for an
// empty run.
struct RunBound {
  std::string kind;
  std::string detail;
  std::string text() const { return detail.empty() ? kind : kind + " (" + detail + ")"; }
};
RunBound boundOf(const TlmReportInput& in, std::size_t algorithm);
// The report's "bound by": the bottleneck study's answer with the heuristic as a detail when
// the run has a study, the heuristic's otherwise.
RunBound reportedBound(const TlmReportInput& in, std::size_t algorithm);

}  // namespace hsvsim::report
