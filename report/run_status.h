#pragma once
// The state of a run's output directory, in "<out>/status.json", so that a failed or
// interrupted run never looks like a finished one (docs/cli.md). It says "running" from the
// moment the directory is taken until the run ends, then "complete" (every output written;
// the exit code still tells whether the results were exact) or "failed" (with the exit code
// and the error). A "running" status that no process is writing means the run died. It also
// lists the outputs the run wrote ("outputs"), which a later run in the same directory
// replaces (report/output_directory.h).

#include <filesystem>
#include <string>

namespace hsvsim::report {

class RunStatus {
 public:
  // Writes "running" into `out_dir` (which exists); throws std::runtime_error naming the
  // file when it cannot.
  RunStatus(std::string out_dir, std::string command);
  // A run left without complete() or fail() is recorded as failed.
  ~RunStatus();
  RunStatus(const RunStatus&) = delete;
  RunStatus& operator=(const RunStatus&) = delete;

  // Prints "hsvsim: <error>" to stderr, records the failure and returns `exit_code`.
  int fail(int exit_code, const std::string& error);
  // Records that every output is written; returns `exit_code` (0, or 1 for a mismatch).
  // When the status itself cannot be written, prints why and returns the output error.
  int complete(int exit_code);

 private:
  bool write(const std::string& status, int exit_code, const std::string& error);

  std::string dir_, path_, command_;
  // Outputs written from here on are the run's: a little before the run began, as the file
  // system's clock is coarser than the system's.
  std::filesystem::file_time_type since_;
  bool finished_ = false;
};

}  // namespace hsvsim::report
