#include "testbench/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace hsvsim::testbench {

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled && ::isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}

void ProgressLine::update(const std::string& what, double fraction) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\rhsvsim: %s, %.1f s elapsed", what.c_str(), elapsed);
  if (fraction > 0.0 && fraction <= 1.0) {
    std::fprintf(stderr, ", about %.1f s left", elapsed * (1.0 - fraction) / fraction);
  }
  std::fprintf(stderr, "  ");
  std::fflush(stderr);
  open_ = true;
}

void ProgressLine::breakLine() {
  if (!open_) return;
  std::fprintf(stderr, "\n");
  std::fflush(stderr);
  open_ = false;
}

}  // namespace hsvsim::testbench
