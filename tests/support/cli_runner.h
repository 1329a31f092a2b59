#pragma once
// Runs the hsvsim binary (HSVSIM_BINARY, defined by the test target) or any command line and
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

// Writes `text` to dir/spec.json (creating dir) and returns its path.
inline std::string writeSpec(const std::filesystem::path& dir, const std::string& text) {
  std::filesystem::create_directories(dir);
  std::string path = (dir / "spec.json").string();
  std::ofstream(path) << text;
  return path;
}

// Runs a shell command line, capturing its stdout and stderr.
inline CliResult runShell(const std::string& command) {
  const std::filesystem::path io = scratch("io");
  std::filesystem::create_directories(io);
  const std::string out = (io / "stdout").string(), err = (io / "stderr").string();
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// `cd dir && env hsvsim args` when dir is given, with `env` ("NAME=value ...") set for it.
inline CliResult runHsvsim(const std::string& args, const std::string& dir = "",
                           const std::string& env = "") {
  const std::string cd = dir.empty() ? "" : "cd " + dir + " && ";
  return runShell(cd + env + (env.empty() ? "" : " ") + HSVSIM_BINARY + " " + args);
}

}  // namespace hsvsim::test
