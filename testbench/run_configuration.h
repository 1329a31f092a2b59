#pragma once
// The configuration a run is given (docs/configuration.md): a configuration file or the name
// of one in configs/, with --set key=value settings applied over it in order.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "modules/pipeline_config.h"

namespace hsvsim::testbench {

// The configuration file (if any) with the settings applied over it; throws
// config::ConfigError naming the file and line, or the key.
hw::PipelineConfig loadConfiguration(const std::string& config_file,
                                     const std::vector<std::string>& settings);
// The same over a configuration document already read.
hw::PipelineConfig loadConfiguration(nlohmann::json document,
                                     const std::vector<std::string>& settings);

}  // namespace hsvsim::testbench
