#include "testbench/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hsvsim::testbench {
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
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(args[0] + ": cannot start: " + std::strerror(error));
  return pid;
}

std::optional<ChildExit> waitForChild() {
  int status = 0;
  const pid_t pid = ::waitpid(-1, &status, 0);
  if (pid < 0 && errno == EINTR) return std::nullopt;
  if (pid < 0) {
    throw std::runtime_error(std::string("waiting for a child: ") + std::strerror(errno));
  }
  return exitOf(pid, status);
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

constexpr int kTerminationSignals[3] = {SIGINT, SIGTERM, SIGHUP};
volatile std::sig_atomic_t g_received = 0;

void onTermination(int signal) {
  g_received = signal;
}

}  // namespace

TerminationSignals::TerminationSignals() {
  g_received = 0;
  struct sigaction action {};
  action.sa_handler = onTermination;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR
  for (int i = 0; i < 3; ++i) sigaction(kTerminationSignals[i], &action, &previous_[i]);
}

TerminationSignals::~TerminationSignals() {
  for (int i = 0; i < 3; ++i) sigaction(kTerminationSignals[i], &previous_[i], nullptr);
}

int TerminationSignals::received() const {
  return g_received;
}

std::string executablePath() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

}  // namespace hsvsim::testbench
