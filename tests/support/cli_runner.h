#pragma once
// Runs the hsvsim binary (HSVSIM_BINARY, defined by the test target) with arguments and
// captures its exit code, stdout and stderr; scratch directories per test process.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace hsvsim::test {

struct CliResult {
  int exit_code;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// A fresh (removed) path under this process's scratch directory.
inline std::filesystem::path scratch(const std::string& name) {
  std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("hsvsim_cli_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(p);
  return p;
}

// `cd dir && hsvsim args` when dir is given.
inline CliResult runHsvsim(const std::string& args, const std::string& dir = "") {
  const std::filesystem::path io = scratch("io");
  std::filesystem::create_directories(io);
  const std::string out = (io / "stdout").string(), err = (io / "stderr").string();
  const std::string cd = dir.empty() ? "" : "cd " + dir + " && ";
  const std::string cmd = cd + HSVSIM_BINARY + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace hsvsim::test
