// The watchdog: a unit waiting on a FIFO that nobody fills, with work still pending, makes
// the watchdog report which unit is blocked on what and stop the simulation; a run that
// finishes ends the watchdog without a report.

#include <gtest/gtest.h>

#include "modules/unit.h"
#include "modules/watchdog.h"
#include "support/systemc_test_main.h"
#include "tlm/dram.h"

namespace hsvsim::hw {
namespace {

// A unit that waits for one token from a FIFO, then finishes.
class WaitingUnit : public Unit {
 public:
  sc_core::sc_fifo<int> input{"starved_input", 1};
  bool finished = false;
  sc_core::sc_event done;

  WaitingUnit(const sc_core::sc_module_name& name, const PipelineConfig& config)
      : Unit(name, config, 0) {
    SC_HAS_PROCESS(WaitingUnit);
    SC_THREAD(run);
  }

 private:
  void run() {
    spend(10);
    (void)receive(input);
    finished = true;
    done.notify(sc_core::SC_ZERO_TIME);
  }
};

TEST(Watchdog, NamesTheBlockedUnitAndFifo) {
  PipelineConfig config;
  WaitingUnit unit("stuck_unit", config);
  mem::Dram dram("dram", config.memory.dram);
  unit.memory.socket.bind(dram.target_socket);
  Watchdog watchdog(
      "watchdog", sc_core::sc_time(1, sc_core::SC_US), [&] { return unit.finished; }, unit.done);
  test::ExpectedReports expected("hsvsim/watchdog", sc_core::SC_ERROR);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  EXPECT_TRUE(watchdog.fired());
  EXPECT_FALSE(unit.finished);
  EXPECT_NE(expected.lastMessage().find("stuck_unit: idle on input fifo"), std::string::npos)
      << expected.lastMessage();
  EXPECT_NE(expected.lastMessage().find("starved_input"), std::string::npos)
      << expected.lastMessage();
  // It stopped the simulation at the first window without progress.
  EXPECT_LE(sc_core::sc_time_stamp(), sc_core::sc_time(3, sc_core::SC_US));
}

// A unit busy for far longer than the window (one long computation) is not a deadlock.
class SlowUnit : public Unit {
 public:
  bool finished = false;
  sc_core::sc_event done;
  SlowUnit(const sc_core::sc_module_name& name, const PipelineConfig& config)
      : Unit(name, config, 0) {
    SC_HAS_PROCESS(SlowUnit);
    SC_THREAD(run);
  }

 private:
  void run() {
    spend(412000);  // 1 ms at 412 MHz, in one step
    finished = true;
    done.notify(sc_core::SC_ZERO_TIME);
  }
};

TEST(Watchdog, LeavesALongComputationAlone) {
  PipelineConfig config;
  SlowUnit unit("slow_unit", config);
  mem::Dram dram("dram", config.memory.dram);
  unit.memory.socket.bind(dram.target_socket);
  Watchdog watchdog(
      "watchdog", sc_core::sc_time(1, sc_core::SC_US), [&] { return unit.finished; }, unit.done);
  sc_core::sc_start();
  EXPECT_TRUE(unit.finished);
  EXPECT_FALSE(watchdog.fired());
}

}  // namespace
}  // namespace hsvsim::hw
