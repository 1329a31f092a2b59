#pragma once
// What a unit is doing over simulated time: busy computing, waiting for memory, idle for
// want of input, or stalled on a full output or a lock, with what it waits for. Every
// activity is registered, so that the watchdog can name what blocks a stuck pipeline.

#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

namespace hsvsim::modules {

enum class UnitState : std::uint8_t { Idle, Busy, Stalled };

class UnitActivity {
 public:
  explicit UnitActivity(std::string unit);
  ~UnitActivity();
  UnitActivity(const UnitActivity&) = delete;
  UnitActivity& operator=(const UnitActivity&) = delete;

  // Around a blocking wait: the reason names the FIFO, event or lock.
  void block(UnitState state, const std::string& reason);
  void resume();
  // Time spent as `state` (idle or stalled) that a response's timing annotation, not a
  // kernel wait, accounts for.
  void addWaiting(UnitState state, const sc_core::sc_time& time);
  // Work done: time the unit was busy computing or waiting for memory.
  void addBusy(const sc_core::sc_time& compute, const sc_core::sc_time& memory);
  void addWork(std::uint64_t items = 1) { items_ += items; }

  const std::string& unit() const { return unit_; }
  UnitState state() const { return state_; }
  // The state as a number for waveforms: 0 idle, 1 busy, 2 stalled.
  const unsigned char& stateCode() const { return state_code_; }
  const std::string& blockedOn() const { return reason_; }
  bool blocked() const { return !reason_.empty(); }
  std::uint64_t progress() const { return progress_; }
  std::uint64_t items() const { return items_; }
  const sc_core::sc_time& idleTime() const { return idle_; }
  const sc_core::sc_time& stalledTime() const { return stalled_; }
  const sc_core::sc_time& computeTime() const { return compute_; }
  const sc_core::sc_time& memoryTime() const { return memory_; }
  // Restarts the times and the items above for a new frame (tlm/statistics.h); a wait in
  // progress counts in the frame it ends in.
  void closeFrame() {
    idle_ = stalled_ = compute_ = memory_ = sc_core::SC_ZERO_TIME;
    items_ = 0;
  }

  // Every live activity, in construction order.
  static const std::vector<UnitActivity*>& all();

 private:
  std::string unit_;
  // Busy unless it waits: a unit that finds its input ready never blocks.
  UnitState state_ = UnitState::Busy;
  unsigned char state_code_ = 1;
  std::string reason_;
  sc_core::sc_time blocked_since_;
  sc_core::sc_time idle_, stalled_, compute_, memory_;
  std::uint64_t progress_ = 0, items_ = 0;
};

// "stage1: stalled on a free PSV buffer; stage2: idle on fifo setup_to_stage2" for every
// blocked activity; empty when none is.
std::string blockedUnitsReport();

}  // namespace hsvsim::modules
