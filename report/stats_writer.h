#pragma once
// stats.json: every counter of every algorithm with its unit, description, total and
// per-frame values (docs/cli.md).

#include <string>

#include "testbench/golden_run.h"

namespace hsvsim::report {

std::string formatStatsJson(const testbench::GoldenRun& run);

}  // namespace hsvsim::report
