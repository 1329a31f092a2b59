#pragma once
// A Verilated RTL block alone on pins a test drives cycle by cycle (docs/rtl.md,
// "Assertions"): a 2 ns clock, two cycles of reset, then the test's script at each falling
// edge with the cycle's number, from 0. It provokes what a correct transactor never does:
// inputs against the protocol, and the mutants' outputs against it.

#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <systemc>

#include "rtl/verilator_messages.h"
#include "support/systemc_test_main.h"

namespace hsvsim::test {

class PinBenchClock : public sc_core::sc_module {
 public:
  sc_core::sc_clock clk{"clk", 2, sc_core::SC_NS};
  sc_core::sc_signal<bool> rst_n{"rst_n"};
  std::function<void(int)> script;

  explicit PinBenchClock(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {
    rtl::catchVerilatorErrors();
    SC_HAS_PROCESS(PinBenchClock);
    SC_THREAD(drive);
  }

 private:
  void drive() {
    wait(clk.negedge_event());
    wait(clk.negedge_event());
    rst_n.write(true);
    for (int cycle = 0;; ++cycle) {
      wait(clk.negedge_event());
      rtl::checkAssertions("pins", sc_core::sc_time_stamp() - sc_core::sc_time(1, sc_core::SC_NS));
      script(cycle);
    }
  }
};

// Runs `script` on `bench`'s pins until its block's assertion named `label` stops the run
// with `message`; the run stops at the first failure, as later ones follow from it.
template <class Bench>
void expectAssertion(Bench& bench, const std::function<void(Bench&, int)>& script,
                     const std::string& label, const std::string& message) {
  ExpectedReports expected(rtl::kRtlAssertion, sc_core::SC_ERROR);
  bench.script = [&bench, &script, &expected](int cycle) {
    if (expected.count() > 0) {
      sc_core::sc_stop();
      return;
    }
    script(bench, cycle);
  };
  sc_core::sc_start(sc_core::sc_time(200, sc_core::SC_NS));
  ASSERT_EQ(expected.count(), 1);
  EXPECT_NE(expected.lastMessage().find(label), std::string::npos) << expected.lastMessage();
  EXPECT_NE(expected.lastMessage().find(message), std::string::npos) << expected.lastMessage();
}

}  // namespace hsvsim::test
