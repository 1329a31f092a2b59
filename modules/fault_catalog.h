#pragma once
// Every fault a run can arm (`--inject`, docs/verification.md "Fault injection"), gathered
// from the units that declare them, in the order users see them; `--inject` also arms the
// RTL mutations (rtl_mutations.h), which faultCatalog() leaves out.

#include <string>
#include <string_view>
#include <vector>

#include "tlm/fault.h"

namespace hsvsim::modules {

const std::vector<mem::ArmedFault>& faultCatalog();

// The fault or RTL mutation (rtl_mutations.h) named `name`, or null.
mem::ArmedFault faultNamed(std::string_view name);

// "stage1-loses-boundary, stage2-skips-tile, ...", the RTL mutations last, for messages.
std::string faultNames();

// One line a fault, `hsvsim verify --list-faults`: its name, how often it fires and what it
// breaks.
std::string formatFaultTable();

}  // namespace hsvsim::modules
