#include "modules/unit.h"

namespace hsvsim::modules {

Unit::Unit(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
           std::uint32_t outstanding)
    : sc_core::sc_module(name),
      memory_port("memory", outstanding, config.pipeline.timing),
      activity_(this->name()),
      psv_line_bytes_(config.psvLineBytes()),
      period_(1.0e6 / config.pipeline.clock_mhz, sc_core::SC_PS),
      approximately_timed_(config.pipeline.timing == config::TimingMode::ApproximatelyTimed) {
  qk_.reset();
}

template <typename Call>
void Unit::memoryCall(Call&& call) {
  syncForMemory();
  // Approximately timed, the call waits in this thread: the wait is kernel time.
  const sc_core::sc_time before = localTime();
  const sc_core::sc_time after = sc_core::sc_time_stamp() + call(qk_.get_local_time());
  qk_.set(after - sc_core::sc_time_stamp());
  activity_.addBusy(sc_core::SC_ZERO_TIME, after - before);
}

void Unit::spend(std::uint64_t cycles) {
  spendWithoutSync(cycles);
  syncIfNeeded();
}

void Unit::spendWithoutSync(std::uint64_t cycles) {
  const sc_core::sc_time t = period_ * static_cast<double>(cycles);
  qk_.inc(t);
  activity_.addBusy(t, sc_core::SC_ZERO_TIME);
}

void Unit::read(mem::TrafficClass traffic, std::uint64_t address, void* data,
                std::uint32_t length) {
  memoryCall([&](const sc_core::sc_time& now) {
    return memory_port.read(traffic, address, data, length, now);
  });
}

MemoryPort::Ticket Unit::startRead(mem::TrafficClass traffic, std::uint64_t address, void* data,
                                   std::uint32_t length) {
  MemoryPort::Ticket ticket;
  memoryCall([&](const sc_core::sc_time& now) {
    return memory_port.startRead(traffic, address, data, length, now, ticket);
  });
  return ticket;
}

void Unit::finishRead(const MemoryPort::Ticket& ticket) {
  memoryCall([&](const sc_core::sc_time& now) { return memory_port.finishRead(ticket, now); });
}

void Unit::write(mem::TrafficClass traffic, std::uint64_t address, const void* data,
                 std::uint32_t length) {
  memoryCall([&](const sc_core::sc_time& now) {
    return memory_port.write(traffic, address, data, length, now);
  });
}

PsvLineBuffer Unit::psvLineRegister(std::uint32_t window) {
  PsvLineBuffer line(psv_line_bytes_, [this](bool write, std::uint64_t address, std::uint8_t* data,
                                             std::uint32_t length) {
    transfer(write, mem::TrafficClass::Psv, address, data, length);
  });
  line.setReadAhead(
      window,
      [this](std::uint64_t address, std::uint8_t* data, std::uint32_t length) {
        return startRead(mem::TrafficClass::Psv, address, data, length).sequence;
      },
      [this](std::uint64_t token) { finishRead(MemoryPort::Ticket{token}); });
  return line;
}

void Unit::control(ControlPort& port, const ControlPort::Request& request, UnitState state,
                   const std::string& reason) {
  sync();
  activity_.block(state, reason);
  const sc_core::sc_time annotation = port.transport(request);
  activity_.resume();
  if (annotation > sc_core::SC_ZERO_TIME) {
    qk_.set(annotation);
    activity_.addWaiting(state, annotation);
  }
}

void Unit::waitForMemoryUntil(const sc_core::sc_time& offset) {
  const sc_core::sc_time before = qk_.get_local_time();
  if (offset <= before) return;
  qk_.set(offset);
  activity_.addBusy(sc_core::SC_ZERO_TIME, offset - before);
}

void Unit::drainMemory() {
  memoryCall([&](const sc_core::sc_time& now) { return memory_port.drain(now); });
}

std::vector<mem::Statistic> Unit::statistics() const {
  const auto ns = [](const sc_core::sc_time& t) { return t.to_seconds() * 1e9; };
  return {
      {"compute_time", "ns", "time busy computing at the unit's throughput",
       ns(activity_.computeTime())},
      {"memory_wait_time", "ns", "time waiting for memory: both kinds below",
       ns(activity_.memoryTime())},
      {"memory_queue_wait_time", "ns",
       "time waiting for a free request-queue entry or the memory's END_REQ (bandwidth)",
       ns(memory_port.queueWait())},
      {"memory_data_wait_time", "ns", "time waiting for read data (latency)",
       ns(memory_port.dataWait())},
      {"idle_time", "ns", "time waiting for input", ns(activity_.idleTime())},
      {"stalled_time", "ns", "time stalled on a full output, a lock or buffer space",
       ns(activity_.stalledTime())},
      {"items", "count", "work items (triangles, tiles or frames, per unit) processed",
       static_cast<double>(activity_.items())},
      {"memory_transactions", "count", "timed transactions issued to the memory system",
       static_cast<double>(memory_port.transactions())},
  };
}

void Unit::closeFrame() {
  activity_.closeFrame();
  memory_port.closeFrame();
}

}  // namespace hsvsim::modules
