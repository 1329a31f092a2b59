#pragma once
// `hsvsim sweep` (docs/exploration.md): a sweep specification's points run, resumed,
// followed or collected.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common_options.h"
#include "sweep/sweep_driver.h"

namespace hsvsim::app {

class SweepSubcommand {
 public:
  explicit SweepSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  sweep::SweepOptions o_;
  std::string launcher_ = "local";
};

}  // namespace hsvsim::app
