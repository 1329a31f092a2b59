#pragma once
// Deliberate model bugs, to show that the testbench catches what it must (docs/
// verification.md, "Fault injection"). `--inject NAME` arms one for a run; the unit it lives
// in fires it at every period-th opportunity, the same ones on every run. Unarmed, a
// trigger costs one predictable branch where the opportunity arises.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsvsim::mem {

enum class Fault : std::uint8_t {
  None,
  Stage1LosesBoundary,            // Stage 1 does not set a boundary bit it should
  Stage2SkipsTile,                // Stage 2 skips a tile that needs per-pixel work
  FullShadowTooOften,             // Stage 2 sets a tile's FS bit although Smin is 0
  SminSmaxStale,                  // Stage 2 leaves Smin / Smax as they were after per-pixel work
  DelayStreamDropsTriangle,       // the delay stream loses a triangle on its way to Stage 2
  DelayStreamDuplicatesTriangle,  // ... or hands it to Stage 2 twice
  PsvPoolReleasesEarly,           // the PSV pool frees a buffer while its volume still uses it
  CacheDropsWriteBack,            // a cache discards a dirty line instead of writing it back
  DramLosesWrite,                 // the DRAM drops a write: later reads return the stale line
};

struct FaultInfo {
  Fault fault;
  std::string_view name;
  std::uint32_t period;  // fires at every period-th opportunity
  std::string_view description;
};

// Every fault but None, in the order of the enum.
const std::vector<FaultInfo>& faultTable();
std::optional<Fault> faultNamed(std::string_view name);
// "stage1-loses-boundary, stage2-skips-tile, ...", for messages.
std::string faultNames();

// A fault's firing points in one unit: fire() is true at every period-th call when `mine`
// is the armed fault, never otherwise.
class FaultTrigger {
 public:
  FaultTrigger(Fault armed, Fault mine);
  bool fire() {
    if (!armed_) return false;
    return ++opportunities_ % period_ == 0;
  }
  bool armed() const { return armed_; }

 private:
  bool armed_;
  std::uint32_t period_ = 1;
  std::uint64_t opportunities_ = 0;
};

}  // namespace hsvsim::mem
