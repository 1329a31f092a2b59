#include "config/run_configuration.h"

#include <utility>

#include "config/config_error.h"
#include "config/dotted_key.h"
#include "config/input_error.h"
#include "config/json_document.h"
#include "config/named_configuration.h"

namespace hsvsim::config {

PipelineConfig loadConfiguration(const std::string& config_file,
                                 const std::vector<std::string>& settings) {
  nlohmann::json document = nlohmann::json::object();
  if (!config_file.empty()) {
    try {
      document = loadJsonFile(configurationFilePath(config_file));
    } catch (const InputError& e) {
      throw ConfigError(e.what());
    }
  }
  return loadConfiguration(std::move(document), settings);
}

PipelineConfig loadConfiguration(nlohmann::json document,
                                 const std::vector<std::string>& settings) {
  for (const std::string& s : settings) applySetting(document, s);
  return loadPipelineConfig(document);
}

}  // namespace hsvsim::config
