#pragma once
// What a run arms in a pipeline for debugging and verification, beside its configuration: a
// deliberate bug to inject (tlm/fault.h), the transaction trace its memory traffic and tile
// decisions are recorded in (tlm/transaction_trace.h), and whether its RTL blocks measure
// Verilator's code coverage (rtl/block_build.h). None is configuration: a configuration file
// never carries them, and all are off by default.

#include "tlm/fault.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {

struct DebugHooks {
  mem::ArmedFault fault = nullptr;
  mem::TransactionTrace* trace = nullptr;  // null: nothing traced
  bool rtl_coverage = false;               // the RTL blocks Verilated with line and toggle coverage
};

}  // namespace hsvsim::modules
