#include "modules/unit.h"

namespace hsvsim::hw {

Unit::Unit(const sc_core::sc_module_name& name, const PipelineConfig& config)
    : sc_core::sc_module(name),
      memory_port("memory", config.requests_in_flight),
      config_(config),
      activity_(this->name()),
      period_(1.0e6 / config.clock_mhz, sc_core::SC_PS) {
  qk_.reset();
}

void Unit::spend(std::uint64_t cycles) {
  const sc_core::sc_time t = period_ * static_cast<double>(cycles);
  qk_.inc(t);
  activity_.addBusy(t, sc_core::SC_ZERO_TIME);
  syncIfNeeded();
}

void Unit::read(mem::TrafficClass traffic, std::uint64_t address, void* data,
                std::uint32_t length) {
  const sc_core::sc_time before = qk_.get_local_time();
  const sc_core::sc_time after = memory_port.read(traffic, address, data, length, before);
  qk_.set(after);
  activity_.addBusy(sc_core::SC_ZERO_TIME, after - before);
}

void Unit::write(mem::TrafficClass traffic, std::uint64_t address, const void* data,
                 std::uint32_t length) {
  const sc_core::sc_time before = qk_.get_local_time();
  const sc_core::sc_time after = memory_port.write(traffic, address, data, length, before);
  qk_.set(after);
  activity_.addBusy(sc_core::SC_ZERO_TIME, after - before);
}

void Unit::waitForMemoryUntil(const sc_core::sc_time& offset) {
  const sc_core::sc_time before = qk_.get_local_time();
  if (offset <= before) return;
  qk_.set(offset);
  activity_.addBusy(sc_core::SC_ZERO_TIME, offset - before);
}

void Unit::drainMemory() {
  const sc_core::sc_time before = qk_.get_local_time();
  const sc_core::sc_time after = memory_port.drain(before);
  qk_.set(after);
  activity_.addBusy(sc_core::SC_ZERO_TIME, after - before);
}

std::vector<mem::Statistic> Unit::statistics() const {
  const auto ns = [](const sc_core::sc_time& t) { return t.to_seconds() * 1e9; };
  return {
      {"compute_time", "ns", "time busy computing at the unit's throughput",
       ns(activity_.computeTime())},
      {"memory_wait_time", "ns", "time waiting for memory with the request queue full",
       ns(activity_.memoryTime())},
      {"idle_time", "ns", "time waiting for input", ns(activity_.idleTime())},
      {"stalled_time", "ns", "time stalled on a full output, a lock or buffer space",
       ns(activity_.stalledTime())},
      {"items", "count", "work items (triangles, tiles or frames, per unit) processed",
       static_cast<double>(activity_.items())},
      {"memory_transactions", "count", "timed transactions issued to the memory system",
       static_cast<double>(memory_port.transactions())},
  };
}

}  // namespace hsvsim::hw
