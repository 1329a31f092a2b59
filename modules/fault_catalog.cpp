#include "modules/fault_catalog.h"

#include <algorithm>

#include "modules/delay_stream.h"
#include "modules/psv_pool.h"
#include "modules/rtl_mutations.h"
#include "modules/stage1.h"
#include "modules/stage2.h"
#include "tlm/cache.h"
#include "tlm/dram.h"

namespace hsvsim::modules {

const std::vector<mem::ArmedFault>& faultCatalog() {
  static const std::vector<mem::ArmedFault> catalog{
      &kStage1LosesBoundary,  &kStage2SkipsTile,          &kFullShadowTooOften,
      &kSminSmaxStale,        &kDelayStreamDropsTriangle, &kDelayStreamDuplicatesTriangle,
      &kPsvPoolReleasesEarly, &mem::kCacheDropsWriteBack, &mem::kDramLosesWrite,
  };
  return catalog;
}

mem::ArmedFault faultNamed(std::string_view name) {
  for (const mem::ArmedFault f : faultCatalog()) {
    if (f->name == name) return f;
  }
  for (const RtlMutation* m : rtlMutations()) {
    if (m->info.name == name) return &m->info;
  }
  return nullptr;
}

std::string faultNames() {
  std::string names;
  for (const mem::ArmedFault f : faultCatalog()) {
    if (!names.empty()) names += ", ";
    names += f->name;
  }
  for (const RtlMutation* m : rtlMutations()) names += ", " + std::string(m->info.name);
  return names;
}

std::string formatFaultTable() {
  std::size_t width = 0;
  for (const mem::ArmedFault f : faultCatalog()) width = std::max(width, f->name.size());
  std::string out;
  for (const mem::ArmedFault f : faultCatalog()) {
    const std::string every = "1 in " + std::to_string(f->period);
    out += std::string(f->name) + std::string(width - f->name.size() + 2, ' ') + every +
           std::string(9 - every.size(), ' ') + std::string(f->description) + "\n";
  }
  return out;
}

}  // namespace hsvsim::modules
