#pragma once
// The Table-1 style report: per algorithm, per-frame averages of the paper's rows, the
// ratios to BF and DB, tile classification counts and the exactness verdict.

#include <string>

#include "testbench/golden_run.h"

namespace hsvsim::report {

std::string formatTable1Report(const testbench::GoldenRun& run);
std::string formatTable1Csv(const testbench::GoldenRun& run);

}  // namespace hsvsim::report
