#pragma once
// Runs the hsvsim binary (HSVSIM_BINARY) with stdout and stderr on a pseudo-terminal, where
// progress lines are shown; a test using it links libutil (forkpty).

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace hsvsim::test {

// What hsvsim wrote to the terminal, stdout and stderr interleaved.
inline std::string runOnTerminal(const std::vector<std::string>& args) {
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(HSVSIM_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(HSVSIM_BINARY, argv.data());
    ::_exit(127);
  }
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(master, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return text;
}

}  // namespace hsvsim::test
