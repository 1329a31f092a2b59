#include "testbench/config_command.h"

#include <algorithm>
#include <array>
#include <iostream>
#include <utility>

#include "modules/parameter_table.h"
#include "stimuli/input_error.h"
#include "stimuli/json_document.h"
#include "testbench/exit_code.h"
#include "testbench/named_configuration.h"

namespace hsvsim::testbench {

hw::PipelineConfig loadConfiguration(const std::string& config_file,
                                     const std::vector<std::string>& settings) {
  nlohmann::json document = nlohmann::json::object();
  if (!config_file.empty()) {
    try {
      document = stimuli::loadJsonFile(configurationFilePath(config_file));
    } catch (const stimuli::InputError& e) {
      throw mem::ConfigError(e.what());
    }
  }
  return loadConfiguration(std::move(document), settings);
}

hw::PipelineConfig loadConfiguration(nlohmann::json document,
                                     const std::vector<std::string>& settings) {
  for (const std::string& s : settings) config::applySetting(document, s);
  return hw::loadPipelineConfig(document);
}

std::string formatParameterList(bool markdown) {
  const hw::PipelineConfig defaults;
  std::vector<std::array<std::string, 5>> rows;
  rows.push_back({"key", "default", "unit", "allowed", "description"});
  for (const hw::Parameter& p : hw::parameterTable()) {
    rows.push_back({p.key, hw::valueText(p.value(defaults)), p.unit, p.allowed(), p.description});
  }
  std::string out;
  if (markdown) {
    out = "| key | default | unit | allowed | description |\n|---|---|---|---|---|\n";
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const auto& row = rows[r];
      out += "| `" + row[0] + "` | " + row[1] + " | " + row[2] + " | " + row[3] + " | " + row[4] +
             " |\n";
    }
    return out;
  }
  std::array<std::size_t, 4> width{};
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < width.size(); ++c) {
      out += row[c] + std::string(width[c] - row[c].size() + 2, ' ');
    }
    out += row[4] + "\n";
  }
  return out;
}

int runConfigCommand(const ConfigCommandOptions& o) {
  if (o.dump == o.list) {
    std::cerr << "hsvsim: config needs exactly one of --dump and --list\n";
    return kExitUsage;
  }
  if (o.list) {
    if (!o.config_file.empty() || !o.settings.empty()) {
      std::cerr << "hsvsim: config --list lists the defaults; --config and --set go with --dump\n";
      return kExitUsage;
    }
    std::cout << formatParameterList(o.markdown);
    return kExitOk;
  }
  if (o.markdown) {
    std::cerr << "hsvsim: --markdown goes with --list\n";
    return kExitUsage;
  }
  try {
    std::cout << hw::dumpPipelineConfig(loadConfiguration(o.config_file, o.settings)).dump(2)
              << "\n";
  } catch (const mem::ConfigError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace hsvsim::testbench
