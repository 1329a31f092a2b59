#pragma once
// `hsvsim config` (docs/cli.md): `--dump` prints the complete resolved configuration as
// JSON (every key, defaults included), which `--config` reads back to the same
// configuration; `--list` prints the parameter table (key, default, unit, allowed values,
// description), `--markdown` as the reference table of docs/configuration.md.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace hsvsim::app {

class ConfigSubcommand {
 public:
  explicit ConfigSubcommand(CLI::App& app);
  bool chosen() const { return cmd_->parsed(); }
  int execute();

 private:
  CLI::App* cmd_;
  std::string config_file_;            // JSON or a configuration's name; empty: defaults
  std::vector<std::string> settings_;  // key=value overrides
  bool dump_ = false, list_ = false, markdown_ = false;
};

}  // namespace hsvsim::app
