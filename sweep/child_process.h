#pragma once
// Child processes of a command: started with their standard output and error in a log
// file, and the one job pool that runs many of them at once (sweep points, verify seeds),
// stopped cleanly by a termination signal that may come at any moment.

#include <signal.h>
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hsvsim::sweep {

struct ChildExit {
  pid_t pid = -1;
  int exit_code = -1;  // the child's exit status, -1 when a signal ended it
  int signal = 0;      // the signal that ended it, 0 when it exited
};

// Starts `args` (args[0] the executable, found on PATH when it has no slash) with stdin from
// /dev/null, stdout and stderr to `log` (truncated) and no signal blocked. Throws
// std::runtime_error naming what failed.
pid_t startChild(const std::vector<std::string>& args, const std::string& log);

// Runs `args` as startChild does and waits for it to end.
ChildExit runChild(const std::vector<std::string>& args, const std::string& log);

// Until the object goes, SIGINT, SIGTERM and SIGHUP are held instead of ending the process
// (and SIGCHLD, for JobPool to wait on): a command that holds them asks received() at the
// moments it can stop cleanly, so that a signal at any moment ends it the same way. At most
// one object at a time.
class TerminationSignals {
 public:
  TerminationSignals();
  // A signal still held is then delivered, and ends the process as it would have.
  ~TerminationSignals();
  TerminationSignals(const TerminationSignals&) = delete;
  TerminationSignals& operator=(const TerminationSignals&) = delete;

  // The first termination signal that came, 0 while none has; does not wait.
  int received();
  // Waits until a child ends or a termination signal comes.
  void wait();

 private:
  sigset_t held_{}, previous_mask_{};
  struct sigaction previous_child_ {};
  int received_ = 0;
};

// Runs jobs 0, 1, ... as child processes, at most `jobs` at once, while `more()` allows;
// start(k) starts job k and returns its pid, ended(k, exit) is told of each end. A
// termination signal stops it: no job starts after it, the running ones get SIGTERM and are
// waited for (ended is still told). Returns the signal, 0 when every job ran.
//
// Tests: HSVSIM_TEST_SIGNAL_AFTER_REAP=N sends signal N to the process just after the first
// child is reaped, the moment that once lost a signal (docs/verification.md).
class JobPool {
 public:
  JobPool(TerminationSignals& signals, unsigned jobs) : signals_(signals), jobs_(jobs) {}

  int run(std::size_t count, const std::function<pid_t(std::size_t)>& start,
          const std::function<void(std::size_t, const ChildExit&)>& ended,
          const std::function<bool()>& more);
  // The jobs running; in ended(), those still running besides the one that ended.
  std::size_t running() const { return running_.size(); }

 private:
  // Reaps every child that has ended; false when none had.
  bool reap(const std::function<void(std::size_t, const ChildExit&)>& ended);

  TerminationSignals& signals_;
  unsigned jobs_;
  std::map<pid_t, std::size_t> running_;
  bool test_signal_sent_ = false;
};

// The path of the running executable, for starting copies of it.
std::string executablePath();

// `args` as one line a POSIX shell runs as the same arguments (each quoted where it needs
// to be): the commands hsvsim prints for repeating something.
std::string commandLine(const std::vector<std::string>& args);

}  // namespace hsvsim::sweep
