#include "tlm/memory_config.h"

namespace hsvsim::mem {

using Json = nlohmann::json;

void applySetting(Json& document, const std::string& setting) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + setting + "': expected key=value");
  }
  const std::string key = setting.substr(0, eq), text = setting.substr(eq + 1);
  Json value = Json::parse(text, nullptr, false);
  if (value.is_discarded() || value.is_object() || value.is_array()) value = text;
  Json* node = &document;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError("--set '" + setting + "': empty key component");
    if (!node->is_object()) {
      if (!node->is_null()) throw ConfigError("--set " + key + ": " + part + " is not a section");
      *node = Json::object();
    }
    if (dot == std::string::npos) {
      (*node)[part] = value;
      return;
    }
    node = &(*node)[part];
    start = dot + 1;
  }
}

}  // namespace hsvsim::mem
