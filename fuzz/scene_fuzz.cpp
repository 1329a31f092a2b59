// Fuzz target: scene descriptions, from JSON text to a parsed description. Every input
// either parses or gives an InputError naming the file and key or line.

#include <cstdint>
#include <string_view>

#include "config/input_error.h"
#include "config/json_document.h"
#include "stimuli/scene_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    hsvsim::stimuli::parseSceneDescription(hsvsim::config::parseJsonDocument(text, "scene.json"),
                                           "scene.json", ".");
  } catch (const hsvsim::config::InputError&) {
  }
  return 0;
}
