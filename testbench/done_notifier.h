#pragma once
// Notifies an event once every stimulus driver of a run has finished: the watchdog and the
// wave trace stop on it.

#include <memory>
#include <vector>

#include <systemc>

#include "testbench/stimulus_driver.h"

namespace hsvsim::testbench {

class DoneNotifier : public sc_core::sc_module {
 public:
  DoneNotifier(const sc_core::sc_module_name& name,
               const std::vector<std::unique_ptr<StimulusDriver>>& drivers,
               sc_core::sc_event& all_done)
      : sc_core::sc_module(name), drivers_(drivers), all_done_(all_done) {
    SC_HAS_PROCESS(DoneNotifier);
    SC_THREAD(run);
  }

 private:
  void run() {
    for (const auto& d : drivers_) {
      if (!d->finished()) wait(d->finishedEvent());
    }
    all_done_.notify(sc_core::SC_ZERO_TIME);
  }

  const std::vector<std::unique_ptr<StimulusDriver>>& drivers_;
  sc_core::sc_event& all_done_;
};

}  // namespace hsvsim::testbench
