#pragma once
// The pipeline's clock as a transactor gives it to its RTL block (docs/rtl.md, "Clock"):
// edges on the pipeline's clock grid (rising at multiples of the period), running only
// while the block has a transfer on its pins, as clock gating would. A transactor drives
// its block's inputs at a falling edge and samples the handshakes just before the rising
// edge that takes them, so no input changes in the delta of an edge.

#include <systemc>

namespace hsvsim::rtl {

class GatedClock {
 public:
  GatedClock(const char* name, double clock_mhz)
      : signal(name), period_(1.0e6 / clock_mhz, sc_core::SC_PS) {}

  sc_core::sc_signal<bool> signal;

  // Waits for the next falling edge at or after now and drives it.
  void fall() {
    // Falling edges are at k * period + half, in the kernel's time resolution.
    const sc_core::sc_time::value_type period = period_.value(), half = period / 2;
    const sc_core::sc_time::value_type now = sc_core::sc_time_stamp().value();
    const sc_core::sc_time::value_type k = now <= half ? 0 : (now - half + period - 1) / period;
    const sc_core::sc_time edge = sc_core::sc_time::from_value(k * period + half);
    if (edge > sc_core::sc_time_stamp()) sc_core::wait(edge - sc_core::sc_time_stamp());
    signal.write(false);
  }
  // Half a period after fall(): the rising edge. Outputs read before it are what the
  // block's registers see at it.
  void waitForRise() const {
    sc_core::wait(sc_core::sc_time::from_value(period_.value() - period_.value() / 2));
  }
  void rise() { signal.write(true); }
  // Holds `rst_n` low over two rising edges, then releases it at the next falling edge: the
  // blocks' synchronous reset before their first transfer.
  void reset(sc_core::sc_signal<bool>& rst_n) {
    rst_n.write(false);
    for (int edge = 0; edge < 2; ++edge) {
      fall();
      waitForRise();
      rise();
    }
    fall();
    rst_n.write(true);
  }
  const sc_core::sc_time& period() const { return period_; }

 private:
  sc_core::sc_time period_;
};

}  // namespace hsvsim::rtl
