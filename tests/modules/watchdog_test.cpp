// The watchdog: a unit waiting on a FIFO that nobody fills, with work still pending, makes
// the watchdog report which unit is blocked on what and stop the simulation; a run that
// finishes ends the watchdog without a report.

#include <gtest/gtest.h>

#include "modules/unit.h"
#include "modules/watchdog.h"
#include "support/systemc_test_main.h"
#include "tlm/dram.h"

namespace hsvsim::modules {
namespace {

// A unit that computes for a number of cycles in one step, then, if asked to, waits for one
// token from a FIFO that nobody fills, then finishes.
class TestUnit : public Unit {
 public:
  sc_core::sc_fifo<int> starved{"starved_input", 1};
  FifoIn<int> input{"input"};
  bool finished = false;
  sc_core::sc_event done;

  TestUnit(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
           std::uint64_t cycles, bool waits_for_input)
      : Unit(name, config, 1), cycles_(cycles), waits_for_input_(waits_for_input) {
    input(starved);
    SC_HAS_PROCESS(TestUnit);
    SC_THREAD(run);
  }

 private:
  void run() {
    spend(cycles_);
    if (waits_for_input_) (void)receive(input);
    finished = true;
    done.notify(sc_core::SC_ZERO_TIME);
  }

  std::uint64_t cycles_;
  bool waits_for_input_;
};

// The unit on a DRAM, watched with a window of 1 us.
struct WatchedUnit {
  WatchedUnit(const char* name, std::uint64_t cycles, bool waits_for_input)
      : unit(name, config, cycles, waits_for_input) {
    unit.memory_port.socket.bind(dram.target_socket);
  }

  config::PipelineConfig config;
  TestUnit unit;
  mem::Dram dram{"dram", config.memory.dram};
  Watchdog watchdog{"watchdog", sc_core::sc_time(1, sc_core::SC_US),
                    [this] { return unit.finished; }, unit.done};
};

TEST(Watchdog, NamesTheBlockedUnitAndFifo) {
  WatchedUnit bench("stuck_unit", 10, true);
  test::ExpectedReports expected("hsvsim/watchdog", sc_core::SC_ERROR);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  EXPECT_TRUE(bench.watchdog.fired());
  EXPECT_FALSE(bench.unit.finished);
  EXPECT_NE(expected.lastMessage().find("stuck_unit: idle on input fifo"), std::string::npos)
      << expected.lastMessage();
  EXPECT_NE(expected.lastMessage().find("starved_input"), std::string::npos)
      << expected.lastMessage();
  // It stopped the simulation at the first window without progress.
  EXPECT_LE(sc_core::sc_time_stamp(), sc_core::sc_time(3, sc_core::SC_US));
}

// A unit busy for far longer than the window (one long computation) is not a deadlock.
TEST(Watchdog, LeavesALongComputationAlone) {
  WatchedUnit bench("slow_unit", 412000, false);  // 1 ms at 412 MHz, in one step
  sc_core::sc_start();
  EXPECT_TRUE(bench.unit.finished);
  EXPECT_FALSE(bench.watchdog.fired());
}

}  // namespace
}  // namespace hsvsim::modules
