#pragma once
// The pool of PSV buffers in memory (paper Section 5): Stage 1 locks one at a volume's BSV
// and stalls while none is free; Stage 2 releases it after the volume's ESV.

#include <cstdint>
#include <vector>

#include <systemc>

#include "tlm/statistics.h"

namespace hsvsim::hw {

class PsvPool : public sc_core::sc_object, public mem::StatisticsSource {
 public:
  PsvPool(const char* name, std::uint32_t buffers);

  bool available() const { return !free_.empty(); }
  // A free buffer; the caller waits on released() while none is.
  std::uint32_t lock();
  void release(std::uint32_t buffer);
  const sc_core::sc_event& released() const { return released_; }
  void countStall() { ++stalls_; }

  std::uint32_t locked() const { return locked_; }
  std::vector<mem::Statistic> statistics() const override;
  const char* kind() const override { return "hsvsim_psv_pool"; }

 private:
  std::uint32_t buffers_;
  std::vector<std::uint32_t> free_;  // lowest index on top
  sc_core::sc_event released_;
  std::uint64_t locks_ = 0, stalls_ = 0;
  std::uint32_t max_locked_ = 0, locked_ = 0;
};

}  // namespace hsvsim::hw
