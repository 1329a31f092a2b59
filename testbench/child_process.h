#pragma once
// Child processes of a command, for running sweep points in parallel: started with their
// standard output and error in a log file, waited for one at a time.

#include <sys/types.h>

#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace hsvsim::testbench {

struct ChildExit {
  pid_t pid = -1;
  int exit_code = -1;  // the child's exit status, -1 when a signal ended it
  int signal = 0;      // the signal that ended it, 0 when it exited
};

// Starts `args` (args[0] the executable, found on PATH when it has no slash) with stdin from
// /dev/null and stdout and stderr to `log` (truncated). Throws std::runtime_error naming what
// failed.
pid_t startChild(const std::vector<std::string>& args, const std::string& log);

// Runs `args` as startChild does and waits for it to end.
ChildExit runChild(const std::vector<std::string>& args, const std::string& log);

// Waits for any child to end; nullopt when a signal interrupted the wait.
std::optional<ChildExit> waitForChild();

// Until the object goes: SIGINT, SIGTERM and SIGHUP interrupt waitForChild instead of ending
// the process, and received() says which came (0: none).
class TerminationSignals {
 public:
  TerminationSignals();
  ~TerminationSignals();
  TerminationSignals(const TerminationSignals&) = delete;
  TerminationSignals& operator=(const TerminationSignals&) = delete;
  int received() const;

 private:
  struct sigaction previous_[3];
};

// The path of the running executable, for starting copies of it.
std::string executablePath();

}  // namespace hsvsim::testbench
