#pragma once
// `hsvsim verify` (docs/verification.md): a constrained-random regression.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common_options.h"
#include "verify/regression.h"

namespace hsvsim::app {

class VerifySubcommand {
 public:
  explicit VerifySubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  verify::VerifyOptions o_;
  std::vector<std::string> algorithms_{"all"};
  std::string seeds_;
  bool no_shrink_ = false;
};

}  // namespace hsvsim::app
