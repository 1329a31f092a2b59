#include "modules/rtl_mutations.h"

#include <algorithm>

namespace hsvsim::modules {

const std::vector<const RtlMutation*>& rtlMutations() {
  static const std::vector<const RtlMutation*> mutations{
      &kStage2DecideFlippedComparison,      &kStage2DecidePerPixelWhenLit,
      &kStage2DecideBoundaryFromPsvStencil, &kDelayStreamOffByOneHead,
      &kDelayStreamStuckWriteValid,         &kDelayStreamOverrunsByABeat,
      &kDelayStreamFreesABeatTooMany,       &kDelayStreamCountsWritesTwice,
      &kPsvPoolHighestFreeBuffer,           &kPsvPoolStage2IgnoresStage1Holds};
  return mutations;
}

const RtlMutation* armedMutation(mem::ArmedFault fault) {
  for (const RtlMutation* m : rtlMutations()) {
    if (&m->info == fault) return m;
  }
  return nullptr;
}

bool mutates(mem::ArmedFault fault, std::string_view block) {
  const RtlMutation* m = armedMutation(fault);
  return m && m->block == block;
}

std::uint32_t mutationOf(mem::ArmedFault fault, std::string_view block) {
  return mutates(fault, block) ? armedMutation(fault)->number : 0;
}

std::string formatMutationTable() {
  std::size_t width = 0;
  for (const RtlMutation* m : rtlMutations()) width = std::max(width, m->info.name.size());
  std::string out;
  for (const RtlMutation* m : rtlMutations()) {
    out += std::string(m->info.name) + std::string(width - m->info.name.size() + 2, ' ') +
           std::string(m->info.description) + "\n";
  }
  return out;
}

}  // namespace hsvsim::modules
