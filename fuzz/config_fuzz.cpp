// Fuzz target: configuration files and --set, from JSON text to a validated pipeline
// configuration. An input starting with '{' is a configuration file; otherwise its first
// line is a --set setting applied over the rest, so both paths are exercised. Every input either
// loads or gives an error naming the key.

#include <cstdint>
#include <string>
#include <string_view>

#include "config/dotted_key.h"
#include "modules/pipeline_config.h"
#include "stimuli/input_error.h"
#include "stimuli/json_document.h"

// libsystemc's main() is not used here; the library still names sc_main.
int sc_main(int, char**) {
  return 0;
}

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
    nlohmann::json document = text.empty()
                                  ? nlohmann::json::object()
                                  : hsvsim::stimuli::parseJsonDocument(text, "config.json");
    if (!setting.empty()) hsvsim::config::applySetting(document, setting);
    hsvsim::hw::loadPipelineConfig(document);
  } catch (const hsvsim::stimuli::InputError&) {
  } catch (const hsvsim::config::ConfigError&) {
  }
  return 0;
}
