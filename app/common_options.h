#pragma once
// Options more than one subcommand takes (docs/cli.md): the algorithms, the input frames, a
// fault to inject and the transaction trace; each parsed and checked here once.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "golden/algorithm.h"
#include "report/tlm_session.h"
#include "testbench/frame_source.h"

namespace hsvsim::app {

// Child processes run at once by sweep and verify (-j): far above any machine's cores, far
// below the process table's size.
inline constexpr unsigned kMaxJobs = 4096;

// Accepts bf, db, h, hdb or all, possibly repeated or comma-separated; each algorithm once,
// in the order first named. False with a message on stderr otherwise.
bool parseAlgorithms(const std::vector<std::string>& keys, std::vector<golden::Algorithm>& out);

// The options that choose a command's frames: a stream, or a scene with its frames,
// resolution and submission order.
class InputArguments {
 public:
  InputArguments(CLI::App& cmd, testbench::InputOptions& input);

  // Checks the options and fills the input; false with a message on stderr.
  bool apply();

 private:
  testbench::InputOptions& input_;
  std::string frames_, resolution_, volume_order_, triangle_order_;
  CLI::Option* frames_option_;
  CLI::Option* resolution_option_;
  CLI::Option* volume_order_option_;
  CLI::Option* triangle_order_option_;
};

void addInjectOption(CLI::App& cmd, std::string& inject);
void addTraceOptions(CLI::App& cmd, report::TlmSessionOptions& o);

}  // namespace hsvsim::app
