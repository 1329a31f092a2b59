#include "sweep/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace hsvsim::sweep {
namespace {

ChildExit exitOf(pid_t pid, int status) {
  ChildExit e;
  e.pid = pid;
  if (WIFEXITED(status)) {
    e.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
  }
  return e;
}

}  // namespace

pid_t startChild(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // A child starts with no signal held and the termination signals at their defaults, whatever
  // its parent holds (TerminationSignals).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int error =
      posix_spawnp(&pid, args[0].c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(args[0] + ": cannot start: " + std::strerror(error));
  return pid;
}

ChildExit runChild(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = startChild(args, log);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error(args[0] + ": waiting for it: " + std::strerror(errno));
    }
  }
  return exitOf(pid, status);
}

namespace {

constexpr int kTerminationSignals[] = {SIGINT, SIGTERM, SIGHUP};

// SIGCHLD is held and waited for; a handler keeps it from being discarded as ignored.
void onChildEnded(int) {}

}  // namespace

TerminationSignals::TerminationSignals() {
  sigemptyset(&held_);
  for (const int sig : kTerminationSignals) sigaddset(&held_, sig);
  sigaddset(&held_, SIGCHLD);
  struct sigaction action {};
  action.sa_handler = onChildEnded;
  sigemptyset(&action.sa_mask);
  sigaction(SIGCHLD, &action, &previous_child_);
  sigprocmask(SIG_BLOCK, &held_, &previous_mask_);
}

TerminationSignals::~TerminationSignals() {
  sigprocmask(SIG_SETMASK, &previous_mask_, nullptr);
  sigaction(SIGCHLD, &previous_child_, nullptr);
}

int TerminationSignals::received() {
  sigset_t termination;
  sigemptyset(&termination);
  for (const int sig : kTerminationSignals) sigaddset(&termination, sig);
  const timespec now{0, 0};
  for (int sig; (sig = sigtimedwait(&termination, nullptr, &now)) > 0;) {
    if (received_ == 0) received_ = sig;
  }
  return received_;
}

void TerminationSignals::wait() {
  // Held signals stay pending until taken here, so none that came before the call is missed.
  int sig = -1;
  while ((sig = sigwaitinfo(&held_, nullptr)) < 0 && errno == EINTR) {
  }
  if (sig > 0 && sig != SIGCHLD && received_ == 0) received_ = sig;
}

int JobPool::run(std::size_t count, const std::function<pid_t(std::size_t)>& start,
                 const std::function<void(std::size_t, const ChildExit&)>& ended,
                 const std::function<bool()>& more) {
  std::size_t next = 0;
  bool stopping = false;
  for (;;) {
    if (!stopping && signals_.received()) {
      stopping = true;
      for (const auto& [pid, job] : running_) ::kill(pid, SIGTERM);
    }
    while (!stopping && next < count && running_.size() < jobs_ && more()) {
      const std::size_t job = next++;
      running_[start(job)] = job;
    }
    if (running_.empty()) break;
    if (!reap(ended)) signals_.wait();
  }
  return signals_.received();
}

bool JobPool::reap(const std::function<void(std::size_t, const ChildExit&)>& ended) {
  bool any = false;
  for (;;) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid < 0 && errno == EINTR) continue;
    if (pid <= 0) return any;  // none has ended yet (or, with none running, none is left)
    const auto it = running_.find(pid);
    if (it == running_.end()) continue;
    const std::size_t job = it->second;
    running_.erase(it);
    any = true;
    ended(job, exitOf(pid, status));
    if (!test_signal_sent_) {
      test_signal_sent_ = true;
      if (const char* hook = std::getenv("HSVSIM_TEST_SIGNAL_AFTER_REAP")) {
        ::kill(::getpid(), std::atoi(hook));
      }
    }
  }
}

std::string executablePath() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

namespace {

// An argument as a POSIX shell reads it back.
std::string shellQuoted(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789._=/,:+-") == std::string::npos) {
    return arg;
  }
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string commandLine(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += (line.empty() ? "" : " ") + shellQuoted(a);
  return line;
}

}  // namespace hsvsim::sweep
