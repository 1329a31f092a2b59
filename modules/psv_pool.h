#pragma once
// The pool of PSV buffers as a TLM unit (psv_buffer_pool.h): lock and release served by a
// method, and the line interlock comparing the two stages' held lines as wires would, so
// that it is a call, not a transaction. Its RTL twin is rtl/psv_pool.sv.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <systemc>

#include "modules/psv_buffer_pool.h"
#include "modules/psv_free_list.h"
#include "tlm/fault.h"

namespace hsvsim::modules {

// The PSV pool's deliberate bug (tlm/fault.h), in both twins.
inline constexpr mem::FaultInfo kPsvPoolReleasesEarly{
    "psv-pool-releases-early", 2,
    "the PSV pool puts a buffer back on its free list as soon as Stage 1 locks it"};

// Bins of the psv_pool coverpoint (unit_coverage.h), sampled by both twins.
enum PsvPoolEvent : std::size_t { kLockImmediate, kLockStalled, kReleaseOfAFreeBuffer };

class PsvPool : public PsvBufferPool {
 public:
  // `fault`: the run's armed fault (tlm/fault.h); the pool's is kPsvPoolReleasesEarly (above).
  PsvPool(const sc_core::sc_module_name& name, std::uint32_t buffers, config::TimingMode mode,
          mem::ArmedFault fault = nullptr);

  // Whether the other stage holds none of first..last.
  bool linesFree(std::uint64_t first, std::uint64_t last, Stage stage) const {
    const std::vector<LineRange>& other = held_[1 - stage];
    return std::none_of(other.begin(), other.end(),
                        [&](const LineRange& r) { return first <= r.last && r.first <= last; });
  }
  void holdLines(std::uint64_t first, std::uint64_t last, Stage stage,
                 const StageWaits& waits) override;
  // Holds lines the other stage does not hold, at once (a test's stage).
  void holdLines(std::uint64_t first, std::uint64_t last, Stage stage);
  void releaseLines(std::uint64_t first, std::uint64_t last, Stage stage) override;
  const sc_core::sc_event& lineReleased() const { return line_released_; }

  std::uint32_t locked() const override { return free_.locked(); }
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  // Answers every release, then every lock a free buffer can serve.
  void serve();

  std::uint32_t buffers_;
  PsvFreeList free_;
  bool lock_waiting_ = false;  // the oldest lock request found no free buffer
  sc_core::sc_event line_released_;
  struct LineRange {
    std::uint64_t first, last;
    bool operator==(const LineRange& o) const { return first == o.first && last == o.last; }
  };
  std::array<std::vector<LineRange>, 2> held_;  // per stage, the lines it holds
  std::uint64_t locks_ = 0, stalls_ = 0;
  std::uint32_t max_locked_ = 0;
  mem::FaultTrigger early_release_;
};

// The pool's statistics, the same for both twins.
std::vector<mem::Statistic> psvPoolStatistics(std::uint32_t buffers, std::uint64_t locks,
                                              std::uint64_t stalls, std::uint32_t max_locked);

}  // namespace hsvsim::modules
