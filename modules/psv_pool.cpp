#include "modules/psv_pool.h"

#include <algorithm>
#include <cstring>

#include "modules/unit_coverage.h"

namespace hsvsim::modules {

PsvPool::PsvPool(const sc_core::sc_module_name& name, std::uint32_t buffers,
                 config::TimingMode mode, mem::ArmedFault fault)
    : PsvBufferPool(name, mode),
      buffers_(buffers),
      free_(buffers),
      line_released_("line_released"),
      early_release_(fault, kPsvPoolReleasesEarly) {
  SC_HAS_PROCESS(PsvPool);
  SC_METHOD(serve);
  sensitive << lock.arrived() << release.arrived();
  dont_initialize();
}

void PsvPool::serve() {
  while (!release.empty()) {
    ::tlm::tlm_generic_payload& p = release.front();
    std::uint32_t b = 0;
    if (isRegisterAccess(p, true, kReleaseRegister)) {
      std::memcpy(&b, p.get_data_ptr(), sizeof b);
      if (free_.release(b) == PsvFreeList::Release::NotLocked) {
        unitCoverage().psv_pool.sample(kReleaseOfAFreeBuffer);
        p.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
      }
    }
    release.respond();
  }
  while (!lock.empty()) {
    ::tlm::tlm_generic_payload& p = lock.front();
    if (!isRegisterAccess(p, false, kLockRegister)) {
      lock.respond();
      continue;
    }
    if (free_.empty()) {
      // Answered when a buffer is released (this method runs again then).
      if (!lock_waiting_) ++stalls_;
      lock_waiting_ = true;
      return;
    }
    unitCoverage().psv_pool.sample(lock_waiting_ ? kLockStalled : kLockImmediate);
    lock_waiting_ = false;
    ++locks_;
    const bool early = early_release_.fire();
    const std::uint32_t b = free_.take(early);
    // A buffer the fault leaves free counts as locked for the moment of its lock.
    max_locked_ = std::max(max_locked_, free_.locked() + (early ? 1u : 0u));
    std::memcpy(p.get_data_ptr(), &b, sizeof b);
    lock.respond();
  }
}

void PsvPool::holdLines(std::uint64_t first, std::uint64_t last, Stage stage,
                        const StageWaits& waits) {
  waits.stall(line_released_, "a PSV line the other stage holds",
              [&] { return linesFree(first, last, stage); });
  holdLines(first, last, stage);
}

void PsvPool::holdLines(std::uint64_t first, std::uint64_t last, Stage stage) {
  if (!linesFree(first, last, stage)) {
    SC_REPORT_FATAL(name(), "holdLines() of a line the other stage holds");
  }
  held_[stage].push_back({first, last});
}

void PsvPool::releaseLines(std::uint64_t first, std::uint64_t last, Stage stage) {
  std::vector<LineRange>& held = held_[stage];
  const auto it = std::find(held.begin(), held.end(), LineRange{first, last});
  if (it == held.end()) {
    SC_REPORT_FATAL(name(), "releaseLines() of lines the stage does not hold");
  }
  held.erase(it);
  line_released_.notify(sc_core::SC_ZERO_TIME);
}

std::vector<mem::Statistic> psvPoolStatistics(std::uint32_t buffers, std::uint64_t locks,
                                              std::uint64_t stalls, std::uint32_t max_locked) {
  return {
      {"buffers", "count", "PSV buffers in the pool", static_cast<double>(buffers),
       mem::StatisticKind::Constant},
      {"locks", "count", "buffers locked by Stage 1 (one per volume)", static_cast<double>(locks)},
      {"stalls", "count", "BSVs at which Stage 1 found no free buffer and stalled",
       static_cast<double>(stalls)},
      {"max_locked", "count", "most buffers locked at once", static_cast<double>(max_locked),
       mem::StatisticKind::Maximum},
  };
}

std::vector<mem::Statistic> PsvPool::statistics() const {
  return psvPoolStatistics(buffers_, locks_, stalls_, max_locked_);
}

void PsvPool::closeFrame() {
  locks_ = stalls_ = 0;
  max_locked_ = free_.locked();
}

}  // namespace hsvsim::modules
