#pragma once
// The configuration a run is given (docs/configuration.md): a configuration file or the name
// of one in configs/, with --set key=value settings applied over it in order.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/pipeline_config.h"

namespace hsvsim::config {

// The configuration file (if any) with the settings applied over it; throws
// ConfigError naming the file and line, or the key.
PipelineConfig loadConfiguration(const std::string& config_file,
                                 const std::vector<std::string>& settings);
// The same over a configuration document already read.
PipelineConfig loadConfiguration(nlohmann::json document, const std::vector<std::string>& settings);

}  // namespace hsvsim::config
