#pragma once
// stats.json, one schema for the golden model and the TLM model (docs/cli.md): per
// algorithm, every statistic with its unit, description, value in each frame and total.
// The golden model's statistics are its counters; the TLM model's are the same counters
// as its units count them, the simulated time of each pass and every module's statistics,
// named "<module>.<statistic>" relative to the pipeline ("memory.dram.row_hits"). A
// statistic's name is its column in a sweep's results.csv.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "testbench/golden_run.h"
#include "testbench/tlm_run.h"

namespace hsvsim::report {

struct RunStatistic {
  std::string name;
  std::string unit;
  std::string description;
  std::vector<double> per_frame;
  double total = 0.0;
};

std::vector<RunStatistic> goldenStatistics(const testbench::AlgorithmRun& run);
std::vector<RunStatistic> tlmStatistics(const testbench::TlmAlgorithmRun& run);

// {"<name>": {"unit", "description", "per_frame": [...], "total"}}; a value is written as
// an integer when it is one.
nlohmann::ordered_json statisticsJson(const std::vector<RunStatistic>& statistics);

std::string formatStatsJson(const testbench::GoldenRun& run);

}  // namespace hsvsim::report
