#pragma once
// `hsvsim diff A B` (docs/cli.md, "Comparing two runs"): two run directories or two sweep
// directories compared value by value (sweep/run_diff.h); exit 0 when they are equal within
// the tolerance, 1 when they differ, 2 when either is not a result or is damaged.

#include <string>

#include <CLI/CLI.hpp>

namespace hsvsim::app {

class DiffSubcommand {
 public:
  explicit DiffSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  std::string a_, b_;
  double tolerance_ = 0;
};

}  // namespace hsvsim::app
