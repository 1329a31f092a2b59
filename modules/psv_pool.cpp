#include "modules/psv_pool.h"

#include <algorithm>

namespace hsvsim::hw {

PsvPool::PsvPool(const char* name, std::uint32_t buffers)
    : sc_core::sc_object(name),
      buffers_(buffers),
      released_("released"),
      line_released_("line_released") {
  for (std::uint32_t b = buffers; b-- > 0;) free_.push_back(b);
}

std::uint32_t PsvPool::lock() {
  if (free_.empty()) SC_REPORT_FATAL(name(), "lock() with no free PSV buffer");
  const std::uint32_t b = free_.back();
  free_.pop_back();
  ++locks_;
  ++locked_;
  max_locked_ = std::max(max_locked_, locked());
  return b;
}

void PsvPool::release(std::uint32_t buffer) {
  free_.push_back(buffer);
  --locked_;
  std::sort(free_.rbegin(), free_.rend());
  released_.notify(sc_core::SC_ZERO_TIME);
}

void PsvPool::holdLine(std::uint64_t line, Stage stage) {
  if (!lineFree(line, stage)) SC_REPORT_FATAL(name(), "holdLine() of a line the other stage holds");
  held_[stage] = true;
  line_[stage] = line;
}

void PsvPool::releaseLine(Stage stage) {
  held_[stage] = false;
  line_released_.notify(sc_core::SC_ZERO_TIME);
}

std::vector<mem::Statistic> PsvPool::statistics() const {
  return {
      {"buffers", "count", "PSV buffers in the pool", static_cast<double>(buffers_)},
      {"locks", "count", "buffers locked by Stage 1 (one per volume)", static_cast<double>(locks_)},
      {"stalls", "count", "BSVs at which Stage 1 found no free buffer and stalled",
       static_cast<double>(stalls_)},
      {"max_locked", "count", "most buffers locked at once", static_cast<double>(max_locked_)},
  };
}

}  // namespace hsvsim::hw
