#pragma once
// What a run arms in a pipeline for debugging and verification, beside its configuration: a
// deliberate bug to inject (tlm/fault.h) and the transaction trace its memory traffic and
// tile decisions are recorded in (tlm/transaction_trace.h). Neither is configuration: a
// configuration file never carries them, and both are off by default.

#include "tlm/fault.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {

struct DebugHooks {
  mem::ArmedFault fault = nullptr;
  mem::TransactionTrace* trace = nullptr;  // null: nothing traced
};

}  // namespace hsvsim::modules
