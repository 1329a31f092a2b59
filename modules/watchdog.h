#pragma once
// Fails a run whose units stop making progress while work is pending: every `window` of
// simulated time it compares the progress of every registered unit activity; when none
// moved, every unit waits on a FIFO, a lock or buffer space, and the run is not finished,
// it reports which unit is blocked on what (SC_REPORT_ERROR, message type hsvsim/watchdog)
// and stops the simulation. A unit computing through a long stretch is not stuck.

#include <cstdint>
#include <functional>

#include <systemc>

namespace hsvsim::modules {

class Watchdog : public sc_core::sc_module {
 public:
  // finished() says whether all work is done; `done` is notified when it becomes so.
  Watchdog(const sc_core::sc_module_name& name, const sc_core::sc_time& window,
           std::function<bool()> finished, const sc_core::sc_event& done);

  bool fired() const { return fired_; }

 private:
  void run();
  std::uint64_t totalProgress() const;

  sc_core::sc_time window_;
  std::function<bool()> finished_;
  const sc_core::sc_event& done_;
  bool fired_ = false;
};

}  // namespace hsvsim::modules
