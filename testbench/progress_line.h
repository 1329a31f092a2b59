#pragma once
// The one progress line of every long command (run, golden, sweep, verify): "hsvsim: <what>,
// 3.2 s elapsed, about 6.0 s left" on stderr, rewritten in place, only when stderr is a
// terminal, so that logs and pipes never hold it. The estimate assumes the work left goes as
// fast as the work done.

#include <chrono>
#include <string>

namespace hsvsim::testbench {

class ProgressLine {
 public:
  // Shows nothing unless `enabled` and stderr is a terminal.
  explicit ProgressLine(bool enabled = true);
  // Ends an open line, however the work ended.
  ~ProgressLine() { breakLine(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Rewrites the line: `what` ("frame 3 of 8"), then the time elapsed and, once `fraction`
  // of the work is done (0 < fraction <= 1), the time left.
  void update(const std::string& what, double fraction);
  // Ends the line, so that other output starts on a line of its own; the next update starts
  // a new one.
  void breakLine();

  bool shown() const { return enabled_; }

 private:
  bool enabled_;
  bool open_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hsvsim::testbench
