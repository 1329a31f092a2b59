#pragma once
// How a transactor drives a block's input pin at a falling edge (docs/rtl.md, "Clock"):
// only a change is written, and the transactor learns whether the pins changed, which
// decides whether the gated clock must run.

#include <systemc>

namespace hsvsim::rtl {

// Drives `value` onto `pin`; true when that changes it.
template <typename T>
bool drive(sc_core::sc_signal<T>& pin, const T& value) {
  if (pin.read() == value) return false;
  pin.write(value);
  return true;
}

}  // namespace hsvsim::rtl
