#include "rtl/verilator_messages.h"

#include <cstdarg>
#include <cstdio>
#include <vector>

#include <verilated.h>

namespace {

// Every message since the last takeAssertionFailure(), in order.
std::string& pending() {
  static std::string text;
  return text;
}

}  // namespace

void hsvsim_verilator_print(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int length = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (length > 0) {
    std::vector<char> text(static_cast<std::size_t>(length) + 1);
    std::vsnprintf(text.data(), text.size(), format, again);
    pending().append(text.data(), static_cast<std::size_t>(length));
  }
  va_end(again);
}

namespace hsvsim::rtl {

void catchVerilatorErrors() {
  Verilated::threadContextp()->fatalOnError(false);
}

std::string takeAssertionFailure() {
  VerilatedContext* context = Verilated::threadContextp();
  // Called at every edge a transactor clocks: nothing to take is the common case.
  if (pending().empty() && !context->gotError()) return {};
  std::string text;
  text.swap(pending());
  if (!context->gotError()) {
    // A warning or a note: stderr, as Verilator would print it.
    std::fputs(text.c_str(), stderr);
    return {};
  }
  while (!text.empty() && text.back() == '\n') text.pop_back();
  context->gotError(false);
  context->gotFinish(false);
  return text.empty() ? std::string("an RTL assertion failed") : text;
}

void checkAssertions(const char* block, const sc_core::sc_time& edge) {
  const std::string failure = takeAssertionFailure();
  if (failure.empty()) return;
  SC_REPORT_ERROR(kRtlAssertion, (std::string(block) +
                                  ": an RTL assertion failed at the rising "
                                  "edge of " +
                                  edge.to_string() + ": " + failure)
                                     .c_str());
}

}  // namespace hsvsim::rtl
