#pragma once
// What every hardware unit has: a clock, a quantum keeper for temporal decoupling, a
// memory port, its activity (busy / idle / stalled, for statistics and the watchdog), and
// FIFO hand-over that synchronises time and records why the unit waits.

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

// SystemC before the quantum keeper, which does not include it.
#include <systemc>

#include <tlm_utils/tlm_quantumkeeper.h>

#include "config/pipeline_config.h"
#include "modules/control_port.h"
#include "modules/memory_port.h"
#include "modules/psv_buffer_pool.h"
#include "modules/psv_line_buffer.h"
#include "modules/unit_activity.h"
#include "tlm/statistics.h"

namespace hsvsim::modules {

// A unit's FIFO hand-overs, bound at elaboration (SystemC checks that every one is bound)
// and showing the direction in the unit's header.
template <typename T>
using FifoIn = sc_core::sc_port<sc_core::sc_fifo_in_if<T>>;
template <typename T>
using FifoOut = sc_core::sc_port<sc_core::sc_fifo_out_if<T>>;

// The name of the channel a port is bound to, for the unit's activity ("pipeline_h.setup_out").
inline std::string channelName(const sc_core::sc_port_base& port) {
  const auto* channel = dynamic_cast<const sc_core::sc_object*>(port.get_interface());
  return channel ? channel->name() : port.name();
}

class Unit : public sc_core::sc_module, public mem::StatisticsSource {
 public:
  MemoryPort memory_port;

  std::vector<mem::Statistic> statistics() const override;
  // A unit with statistics of its own restarts them and calls this.
  void closeFrame() override;
  const UnitActivity& activity() const { return activity_; }
  // Records the unit's memory transactions and tile decisions into `trace` where it covers
  // them (tlm/transaction_trace.h); null: none.
  void traceInto(mem::TransactionTrace* trace) {
    trace_ = trace;
    memory_port.traceInto(trace);
  }
  // The unit's own time: the kernel's plus its local offset.
  sc_core::sc_time localTime() const { return sc_core::sc_time_stamp() + qk_.get_local_time(); }

 protected:
  // outstanding: the unit's <unit>.outstanding.
  Unit(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
       std::uint32_t outstanding);

  // Busy for a number of clock cycles.
  void spend(std::uint64_t cycles);
  // Busy for a number of cycles without giving the other processes their turn, for work
  // between a read issued ahead and its use that must not let another unit change the
  // data read meanwhile (loosely timed; the quantum is exceeded until the next sync).
  void spendWithoutSync(std::uint64_t cycles);
  // Work on items grouped by PSV line at `per_clock` items a cycle, spent as it goes, so
  // that a line read ahead overlaps the work on the lines before it: before each item,
  // item(line) spends, without a sync, the items done since the last line change when the
  // item starts a new line; finish(total) spends the rest, ceil(total / per_clock) cycles
  // in all. startRun() forgets the line (a new run of plans, psv_line_buffer.h).
  class LinePacedWork {
   public:
    LinePacedWork(Unit& unit, std::uint32_t per_clock) : unit_(unit), per_clock_(per_clock) {}
    void startRun() { line_ = ~std::uint64_t{0}; }
    void item(std::uint64_t line) {
      if (line != line_) {
        line_ = line;
        unit_.spendWithoutSync(done_ / per_clock_ - charged_);
        charged_ = done_ / per_clock_;
      }
      ++done_;
    }
    void finish(std::uint64_t total) {
      unit_.spend((total + per_clock_ - 1) / per_clock_ - charged_);
    }

   private:
    Unit& unit_;
    std::uint32_t per_clock_;
    std::uint64_t line_ = ~std::uint64_t{0};
    std::uint64_t done_ = 0, charged_ = 0;  // items done, cycles spent
  };
  // Busy for ceil(items / per_clock) cycles.
  void spendThroughput(std::uint64_t items, std::uint32_t per_clock) {
    spend((items + per_clock - 1) / per_clock);
  }
  // A read whose data is used at once: returns when it has arrived.
  void read(mem::TrafficClass traffic, std::uint64_t address, void* data, std::uint32_t length);
  // A read issued ahead of its use (a prefetch); finishRead waits for its data.
  MemoryPort::Ticket startRead(mem::TrafficClass traffic, std::uint64_t address, void* data,
                               std::uint32_t length);
  void finishRead(const MemoryPort::Ticket& ticket);
  // The reads (up to two) of one item, a tile, issued ahead of its use.
  struct ItemReads {
    std::array<MemoryPort::Ticket, 2> tickets;
    std::size_t count = 0;
    void add(const MemoryPort::Ticket& t) { tickets.at(count++) = t; }
  };
  // Uses `count` items in order: issue(i, reads) starts item i's reads up to `window`
  // items before use(i), which runs once they have arrived (lighting.prefetch_tiles; Stage 2
  // has its own queue across triangles, tile_fetch_queue.h).
  template <typename Issue, typename Use>
  void readAhead(std::size_t count, std::uint32_t window, Issue&& issue, Use&& use) {
    ahead_.assign(count, ItemReads{});
    const std::size_t w = std::max<std::size_t>(1, window);
    for (std::size_t i = 0; i < std::min(w, count); ++i) issue(i, ahead_[i]);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t k = 0; k < ahead_[i].count; ++k) finishRead(ahead_[i].tickets[k]);
      if (i + w < count) issue(i + w, ahead_[i + w]);
      use(i);
    }
  }
  void write(mem::TrafficClass traffic, std::uint64_t address, const void* data,
             std::uint32_t length);
  void transfer(bool write, mem::TrafficClass traffic, std::uint64_t address, void* data,
                std::uint32_t length) {
    write ? this->write(traffic, address, data, length) : read(traffic, address, data, length);
  }
  // A PSV line register on this unit's memory port, loading up to `window` planned lines
  // ahead of their use (psv_line_buffer.h).
  PsvLineBuffer psvLineRegister(std::uint32_t window);
  // Waits for every memory request in flight.
  void drainMemory();
  // A transaction on one of the unit's control ports (the delay-stream controller, the PSV
  // pool) at the unit's own time: the wait for its response, the target's memory accesses
  // for it included, counts as `state` on `reason`.
  void control(ControlPort& port, const ControlPort::Request& request, UnitState state,
               const std::string& reason);
  // The local offset from sc_time_stamp(), for memory accesses made on the unit's behalf.
  sc_core::sc_time localOffset() const { return qk_.get_local_time(); }
  // Moves the local time on to `offset` (if later), as time spent waiting for memory.
  void waitForMemoryUntil(const sc_core::sc_time& offset);
  bool approximatelyTimed() const { return approximately_timed_; }
  // Before a memory call: approximately timed, the call waits in kernel time; loosely timed,
  // a unit past its quantum syncs, so that no unit runs ahead of the others by more than
  // the quantum and one memory latency, and requests reach the memory in about their
  // time's order.
  void syncForMemory() {
    if (approximately_timed_) {
      sync();
    } else {
      syncIfNeeded();
    }
  }
  void sync() { qk_.sync(); }
  void syncIfNeeded() {
    if (qk_.need_sync()) qk_.sync();
  }

  template <typename T>
  T receive(FifoIn<T>& port) {
    sync();
    if (port->num_available() == 0) {
      activity_.block(UnitState::Idle, "input fifo " + channelName(port));
      T value = port->read();
      activity_.resume();
      return value;
    }
    return port->read();
  }
  template <typename T>
  void send(FifoOut<T>& port, const T& value) {
    sync();
    if (port->num_free() == 0) {
      activity_.block(UnitState::Stalled, "full fifo " + channelName(port));
      port->write(value);
      activity_.resume();
      return;
    }
    port->write(value);
  }
  // Runs call(), which waits in kernel time (a clocked RTL twin), from the unit's own time,
  // and counts the wait as the unit's compute time; returns call()'s result.
  template <typename Call>
  auto computeInKernelTime(Call&& call) {
    sync();
    // A copy: the kernel's time moves on during the call.
    // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
    const sc_core::sc_time before = sc_core::sc_time_stamp();
    auto result = call();
    activity_.addBusy(sc_core::sc_time_stamp() - before, sc_core::SC_ZERO_TIME);
    return result;
  }
  // How this unit's thread waits in the PSV pool's line interlock (psv_buffer_pool.h).
  StageWaits stageWaits() {
    return {[this] { sync(); },
            [this](const sc_core::sc_event& e, const std::string& reason,
                   const std::function<bool()>& ready) { stallUntil(e, reason, ready); }};
  }
  // Waits for `e` until ready() holds, recorded as a stall on `reason`.
  template <typename Ready>
  void stallUntil(const sc_core::sc_event& e, const std::string& reason, Ready ready) {
    if (ready()) return;
    sync();
    activity_.block(UnitState::Stalled, reason);
    while (!ready()) wait(e);
    activity_.resume();
  }

  UnitActivity activity_;
  mem::TransactionTrace* trace_ = nullptr;  // null: nothing traced

 private:
  // Runs a memory-port call at the unit's local time and accounts the wait it returns.
  template <typename Call>
  void memoryCall(Call&& call);

  std::vector<ItemReads> ahead_;
  std::uint32_t psv_line_bytes_;  // a PSV line register's size: the PSV cache's lines
  sc_core::sc_time period_;
  bool approximately_timed_;
  tlm_utils::tlm_quantumkeeper qk_;
};

}  // namespace hsvsim::modules
