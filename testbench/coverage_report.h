#pragma once
// The functional coverage of runs as files and tables (docs/verification.md, "Coverage"):
// the JSON a run writes with --coverage, merged over the seeds of a regression, summarised
// in one line, laid out as a table, and checked against a baseline.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tlm/coverage.h"

namespace hsvsim::testbench {

using CoverageData = std::vector<mem::CoveragePoint>;

nlohmann::json coverageJson(const CoverageData& points);
// Throws stimuli::InputError naming the file and what is wrong with it.
CoverageData readCoverage(const std::string& path);

// Adds `from`'s hits to `into`, point by point and bin by bin (by name); points and bins
// `into` lacks are appended.
void mergeCoverage(CoverageData& into, const CoverageData& from);

struct CoverageSummary {
  std::size_t bins = 0, hit = 0;     // legal bins
  std::vector<std::string> illegal;  // "point/bin" of every illegal bin hit
};
CoverageSummary summarize(const CoverageData& points);

// "Functional coverage: 61 of 98 bins hit (62%)", with the illegal bins hit if any.
std::string coverageSummaryLine(const CoverageData& points);

// Every point: its bins hit out of its bins, and the bins it left empty.
std::string formatCoverageTable(const CoverageData& points);

// "point/bin" of every legal bin `baseline` hit that `now` leaves at zero (or lacks).
std::vector<std::string> binsLost(const CoverageData& baseline, const CoverageData& now);

}  // namespace hsvsim::testbench
