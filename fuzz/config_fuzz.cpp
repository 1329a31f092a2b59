// Fuzz target: configuration files and --set, from JSON text to a validated pipeline
// configuration. An input starting with '{' is a configuration file; otherwise its first
// line is a --set setting applied over the rest, so both paths are exercised. Every input either
// loads or gives an error naming the key.

#include <cstdint>
#include <string>
#include <string_view>

#include "config/config_error.h"
#include "config/dotted_key.h"
#include "config/input_error.h"
#include "config/json_document.h"
#include "config/pipeline_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view text = input;
  std::string setting;
  if (input.empty() || input[0] != '{') {
    const std::size_t newline = input.find('\n');
    setting = std::string(input.substr(0, newline));
    text = newline == std::string_view::npos ? std::string_view() : input.substr(newline + 1);
  }
  try {
    nlohmann::json document = text.empty() ? nlohmann::json::object()
                                           : hsvsim::config::parseJsonDocument(text, "config.json");
    if (!setting.empty()) hsvsim::config::applySetting(document, setting);
    hsvsim::config::loadPipelineConfig(document);
  } catch (const hsvsim::config::InputError&) {
  } catch (const hsvsim::config::ConfigError&) {
  }
  return 0;
}
