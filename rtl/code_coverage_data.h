#pragma once
// Verilator's code coverage of the RTL blocks a process ran in their coverage build
// (rtl/block_build.h), as the text of Verilator's coverage file (report/rtl_code_coverage.h
// reads it; verilator_coverage annotates it). One database per process: every coverage
// block of the run's pipelines counts into it.

#include <string>

namespace hsvsim::rtl {

// Zeroes every count. A transactor running a coverage build calls it as its block leaves
// reset: every block of a run leaves reset at the same edge (rtl/gated_clock.h), and the
// changes of reset and of the configuration's pins are not the block's work.
void restartCodeCoverage();

// The counts so far, a point per instance; throws std::runtime_error when Verilator's file
// cannot be made.
std::string codeCoverageData();

}  // namespace hsvsim::rtl
