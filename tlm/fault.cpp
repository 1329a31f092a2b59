#include "tlm/fault.h"

namespace hsvsim::mem {

const std::vector<FaultInfo>& faultTable() {
  static const std::vector<FaultInfo> table{
      {Fault::Stage1LosesBoundary, "stage1-loses-boundary", 8,
       "Stage 1 leaves a tile's boundary bit clear where the triangle makes it a boundary tile"},
      {Fault::Stage2SkipsTile, "stage2-skips-tile", 8,
       "Stage 2 skips a tile that needs per-pixel work (not fully shadowed)"},
      {Fault::FullShadowTooOften, "fs-too-often", 4,
       "Stage 2 sets a tile's FS bit at a volume's first visit although Smin is 0"},
      {Fault::SminSmaxStale, "smin-smax-stale", 4,
       "Stage 2 writes a tile back after per-pixel work without updating its Smin / Smax"},
      {Fault::DelayStreamDropsTriangle, "delay-stream-drops-triangle", 8,
       "the delay stream reads a triangle from the ring but never hands it to Stage 2"},
      {Fault::DelayStreamDuplicatesTriangle, "delay-stream-duplicates-triangle", 8,
       "the delay stream hands a triangle to Stage 2 twice"},
      {Fault::PsvPoolReleasesEarly, "psv-pool-releases-early", 2,
       "the PSV pool puts a buffer back on its free list as soon as Stage 1 locks it"},
      {Fault::CacheDropsWriteBack, "cache-drops-writeback", 4,
       "a cache discards a dirty line (eviction or end-of-frame flush) instead of writing it "
       "back"},
      {Fault::DramLosesWrite, "dram-loses-write", 16,
       "the DRAM acknowledges a write without storing it: later reads return the stale line"},
  };
  return table;
}

std::optional<Fault> faultNamed(std::string_view name) {
  for (const FaultInfo& f : faultTable()) {
    if (f.name == name) return f.fault;
  }
  return std::nullopt;
}

std::string faultNames() {
  std::string names;
  for (const FaultInfo& f : faultTable()) {
    if (!names.empty()) names += ", ";
    names += f.name;
  }
  return names;
}

FaultTrigger::FaultTrigger(Fault armed, Fault mine) : armed_(armed == mine && mine != Fault::None) {
  for (const FaultInfo& f : faultTable()) {
    if (f.fault == mine) period_ = f.period;
  }
}

}  // namespace hsvsim::mem
