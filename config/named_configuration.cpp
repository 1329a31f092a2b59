#include "config/named_configuration.h"

#include <algorithm>
#include <filesystem>

#include "config/config_error.h"
#include "config/data_directory.h"
#include "config/input_error.h"

namespace hsvsim::config {

namespace fs = std::filesystem;

namespace {

// The named configurations' directory; a data directory not found is a configuration error
// of the run (what asked for a named configuration).
fs::path configurationsDirectory() {
  try {
    return dataDirectory() / "configs";
  } catch (const InputError& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace

std::vector<std::string> builtInConfigurationNames() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(configurationsDirectory())) {
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string configurationFilePath(const std::string& file_or_name) {
  // A path is a file, whose loader names what is wrong with it (missing, a directory).
  // The non-throwing tests: a name too long for a path is not there.
  std::error_code error;
  if (fs::exists(file_or_name, error) || file_or_name.find('/') != std::string::npos) {
    return file_or_name;
  }
  std::string builtin = (configurationsDirectory() / (file_or_name + ".json")).string();
  if (fs::exists(builtin, error)) return builtin;
  std::string names;
  for (const std::string& n : builtInConfigurationNames()) names += (names.empty() ? "" : ", ") + n;
  throw ConfigError(file_or_name +
                    ": no such configuration file or built-in configuration (built-in: " + names +
                    ")");
}

}  // namespace hsvsim::config
