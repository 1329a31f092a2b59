#pragma once
// `hsvsim run` (docs/cli.md), also what `hsvsim` alone runs: a scene or a stream through the
// TLM model, checked against the golden model, with its report and outputs.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common_options.h"
#include "report/tlm_session.h"

namespace hsvsim::app {

class RunSubcommand {
 public:
  explicit RunSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  // With no subcommand: the default scene through every algorithm, with the waves of its
  // first frame.
  void makeDefaultRun();
  int execute();

 private:
  CLI::App* cmd_;
  report::TlmSessionOptions o_;
  InputArguments input_;
  std::vector<std::string> algorithms_{"all"};
  std::string vcd_frames_;
  bool no_images_ = false;
  bool bottleneck_ = false;
  unsigned jobs_ = 1;
  CLI::Option* jobs_option_ = nullptr;
};

}  // namespace hsvsim::app
