#pragma once
// `hsvsim stimuli` (docs/cli.md): a scene's frames (the default scene's without --scene)
// written as a stream file, with a line per frame of what it holds.

#include <string>

#include <CLI/CLI.hpp>

namespace hsvsim::app {

class StimuliSubcommand {
 public:
  explicit StimuliSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  std::string out_, scene_, frames_;
};

}  // namespace hsvsim::app
