#pragma once
// `hsvsim golden` (docs/cli.md): a stream or a scene through the golden model alone.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common_options.h"
#include "report/golden_session.h"

namespace hsvsim::app {

class GoldenSubcommand {
 public:
  explicit GoldenSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  report::GoldenSessionOptions o_;
  InputArguments input_;
  std::vector<std::string> algorithms_{"all"};
  bool no_images_ = false;
};

}  // namespace hsvsim::app
