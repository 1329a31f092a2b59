#include "testbench/run_configuration.h"

#include <utility>

#include "config/dotted_key.h"
#include "config/named_configuration.h"
#include "stimuli/input_error.h"
#include "stimuli/json_document.h"

namespace hsvsim::testbench {

hw::PipelineConfig loadConfiguration(const std::string& config_file,
                                     const std::vector<std::string>& settings) {
  nlohmann::json document = nlohmann::json::object();
  if (!config_file.empty()) {
    try {
      document = stimuli::loadJsonFile(config::configurationFilePath(config_file));
    } catch (const stimuli::InputError& e) {
      throw config::ConfigError(e.what());
    }
  }
  return loadConfiguration(std::move(document), settings);
}

hw::PipelineConfig loadConfiguration(nlohmann::json document,
                                     const std::vector<std::string>& settings) {
  for (const std::string& s : settings) config::applySetting(document, s);
  return hw::loadPipelineConfig(document);
}

}  // namespace hsvsim::testbench
