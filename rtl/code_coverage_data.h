#pragma once
// Verilator's code coverage of the RTL blocks a process ran in their coverage build
// (rtl/block_build.h), as the text of Verilator's coverage file (report/rtl_code_coverage.h
// reads it; verilator_coverage annotates it). One database per process: every coverage
// block of the run's pipelines counts into it.

#include <string>

namespace hsvsim::rtl {

// Zeroes every count a delta after the calling SystemC thread's start, once every Verilated
// model has made its first evaluation: what that evaluation counts (the configuration
// settling on the pins, the statements Verilator counts only then) is not the block's work.
// A transactor running a coverage build calls it from its thread at time 0, before its
// block's reset; every block of a run resets at time 0 (rtl/gated_clock.h).
void restartCodeCoverage();

// The counts so far, a point per instance; throws std::runtime_error when Verilator's file
// cannot be made.
std::string codeCoverageData();

}  // namespace hsvsim::rtl
