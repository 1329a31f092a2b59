#pragma once
// The coverage of a regression (docs/verification.md, "Coverage"): the seeds' coverage files
// merged, laid out as a table, and checked against a baseline, so that a change that stops
// the generator reaching a bin fails the regression.

#include <string>
#include <vector>

#include "report/coverage_report.h"

namespace hsvsim::verify {

using report::CoverageData;

// Adds `from`'s hits to `into`, point by point and bin by bin (by name); points and bins
// `into` lacks are appended.
void mergeCoverage(CoverageData& into, const CoverageData& from);

// Every point: its bins hit out of its bins, the bins it left empty, and its waived bins with
// their reasons (report/coverage_waivers.h).
std::string formatCoverageTable(const CoverageData& points);

// "point/bin" of every legal bin `baseline` hit that `now` leaves at zero (or lacks).
std::vector<std::string> binsLost(const CoverageData& baseline, const CoverageData& now);

}  // namespace hsvsim::verify
