#include "modules/watchdog.h"

#include "modules/unit_activity.h"

namespace hsvsim::modules {

Watchdog::Watchdog(const sc_core::sc_module_name& name, const sc_core::sc_time& window,
                   std::function<bool()> finished, const sc_core::sc_event& done)
    : sc_core::sc_module(name), window_(window), finished_(std::move(finished)), done_(done) {
  SC_HAS_PROCESS(Watchdog);
  SC_THREAD(run);
}

std::uint64_t Watchdog::totalProgress() const {
  std::uint64_t sum = 0;
  for (const UnitActivity* a : UnitActivity::all()) sum += a->progress();
  return sum;
}

void Watchdog::run() {
  std::uint64_t last = totalProgress();
  while (!finished_()) {
    wait(window_, done_);
    if (finished_()) return;
    const std::uint64_t now = totalProgress();
    // A busy unit is computing through a long stretch of its own time: not stuck.
    bool any_busy = false;
    for (const UnitActivity* a : UnitActivity::all()) any_busy = any_busy || !a->blocked();
    if (now == last && !any_busy) {
      fired_ = true;
      const std::string blocked = blockedUnitsReport();
      SC_REPORT_ERROR("hsvsim/watchdog",
                      ("no unit made progress for " + window_.to_string() + " at " +
                       sc_core::sc_time_stamp().to_string() + " with work pending: " +
                       (blocked.empty() ? std::string("no unit is blocked") : blocked))
                          .c_str());
      sc_core::sc_stop();
      return;
    }
    last = now;
  }
}

}  // namespace hsvsim::modules
