#pragma once
// `hsvsim config` (docs/cli.md): `--dump` prints the complete resolved configuration as
// JSON (every key, defaults included), which `--config` reads back to the same
// configuration; `--list` prints the parameter table (key, default, unit, allowed values,
// description), `--markdown` as the reference table of docs/configuration.md.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "modules/pipeline_config.h"

namespace hsvsim::testbench {

struct ConfigCommandOptions {
  std::string config_file;            // JSON; empty: defaults
  std::vector<std::string> settings;  // key=value overrides
  bool dump = false, list = false, markdown = false;
};

int runConfigCommand(const ConfigCommandOptions& options);

// The configuration file (if any) with the settings applied over it; throws
// mem::ConfigError naming the file and line, or the key.
hw::PipelineConfig loadConfiguration(const std::string& config_file,
                                     const std::vector<std::string>& settings);
// The same over a configuration document already read.
hw::PipelineConfig loadConfiguration(nlohmann::json document,
                                     const std::vector<std::string>& settings);

// The parameter table as aligned text, or as a Markdown table.
std::string formatParameterList(bool markdown);

}  // namespace hsvsim::testbench
