#pragma once
// Where an RTL block and its TLM twin first disagree (docs/rtl.md, "Where the twins first
// disagree"). With a block in the loop, the unit that uses its answers, or its transactor,
// also asks the TLM twin's arithmetic on the same inputs and compares; the first difference
// stops the run with a SystemC error of this type, naming the block, the place (frame,
// volume, tile or ring entry), the simulated time and both answers. A fault of `--inject`
// is an input of both, so it shows downstream, not here: this check is for the RTL itself.

#include <string>

namespace hsvsim::modules {

inline constexpr const char* kTwinDisagreement = "hsvsim/rtl-disagreement";

// Stops the run: `block` answered `rtl` where its TLM twin answers `tlm`, at `where`.
void reportTwinDisagreement(const std::string& block, const std::string& where,
                            const std::string& rtl, const std::string& tlm);

}  // namespace hsvsim::modules
