#pragma once
// Deliberate model bugs, to show that the testbench catches what it must (docs/
// verification.md, "Fault injection"). Each unit declares the faults it can have beside
// itself (the caches' in tlm/cache.h, the DRAM's in tlm/dram.h, the hardware units' in
// modules/), and modules/fault_catalog.h lists them all for `--inject NAME`, which arms one
// for a run. The unit fires it at every period-th opportunity, the same ones on every run.
// Unarmed, a trigger costs one predictable branch where the opportunity arises.

#include <cstdint>
#include <string_view>

namespace hsvsim::mem {

struct FaultInfo {
  std::string_view name;
  std::uint32_t period;  // fires at every period-th opportunity
  std::string_view description;
};

// The fault armed for a run: a unit's declared FaultInfo, by address; null for none.
using ArmedFault = const FaultInfo*;

// A fault's firing points in one unit: fire() is true at every period-th call when `mine`
// is the armed fault, never otherwise.
class FaultTrigger {
 public:
  FaultTrigger(ArmedFault armed, const FaultInfo& mine)
      : armed_(armed == &mine), period_(mine.period) {}
  bool fire() {
    if (!armed_) return false;
    return ++opportunities_ % period_ == 0;
  }
  // fire() in two steps, for an opportunity known only after the fault has acted (an RTL
  // block given the fault on a pin): whether the next opportunity fires, and taking it.
  bool firesNext() const { return armed_ && (opportunities_ + 1) % period_ == 0; }
  void pass() {
    if (armed_) ++opportunities_;
  }
  bool armed() const { return armed_; }

 private:
  bool armed_;
  std::uint32_t period_;
  std::uint64_t opportunities_ = 0;
};

}  // namespace hsvsim::mem
