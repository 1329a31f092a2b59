#pragma once
// Verilator's runtime prints through VL_PRINTF, which the Verilated models are compiled to
// route here (rtl/CMakeLists.txt): nothing reaches stdout, which carries hsvsim's report,
// and the message of a failed RTL assertion becomes the run's error (docs/rtl.md,
// "Assertions"). Included into every Verilated source, so it declares only C++ names.

#include <string>

#include <systemc>

// printf's signature, for VL_PRINTF.
void hsvsim_verilator_print(const char* format, ...) __attribute__((format(printf, 1, 2)));

namespace hsvsim::rtl {

// The message type of the SystemC error a failed RTL assertion stops the run with.
inline constexpr const char* kRtlAssertion = "hsvsim/rtl-assertion";

// Makes a failed assertion ($error, $stop) not end the process but wait for
// takeAssertionFailure(); call once before the first Verilated model runs.
void catchVerilatorErrors();

// The messages Verilator printed for the errors since the last call, with Verilator's
// error state cleared; empty when there were none.
std::string takeAssertionFailure();

// Stops the run (SC_REPORT_ERROR of type kRtlAssertion) if an assertion failed since the
// last call, naming `block` and the rising edge at `edge`.
void checkAssertions(const char* block, const sc_core::sc_time& edge);

}  // namespace hsvsim::rtl
