#pragma once
// The functional coverage of a run as a file (docs/verification.md, "Coverage"): the JSON a
// run writes with --coverage and reads back, and its summary in one line.
// verify/coverage_closure.h merges it over a regression's seeds.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tlm/coverage.h"

namespace hsvsim::report {

using CoverageData = std::vector<mem::CoveragePoint>;

nlohmann::json coverageJson(const CoverageData& points);
// Throws config::InputError naming the file and what is wrong with it.
CoverageData readCoverage(const std::string& path);

struct CoverageSummary {
  std::size_t bins = 0, hit = 0;  // legal bins, the waived ones apart (report/coverage_waivers.h)
  std::vector<std::string> illegal;     // "point/bin" of every illegal bin hit
  std::vector<std::string> waived;      // "point/bin" of every waived bin
  std::vector<std::string> waived_hit;  // of those, the ones hit: their waivers are wrong
};
CoverageSummary summarize(const CoverageData& points);

// "Functional coverage: 61 of 98 bins hit (62%), 1 waived as unreachable", with the illegal
// bins hit and the waived bins hit, if any.
std::string coverageSummaryLine(const CoverageData& points);

}  // namespace hsvsim::report
