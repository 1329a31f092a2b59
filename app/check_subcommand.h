#pragma once
// `hsvsim check` (docs/cli.md): a stream through the TLM model against the golden model;
// exit code 0 only when bit-exact.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common_options.h"
#include "report/tlm_session.h"

namespace hsvsim::app {

class CheckSubcommand {
 public:
  explicit CheckSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  report::TlmSessionOptions o_;
  std::vector<std::string> algorithms_{"all"};
};

}  // namespace hsvsim::app
