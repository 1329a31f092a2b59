#include "config/dotted_key.h"

namespace hsvsim::config {

using Json = nlohmann::json;

namespace {

bool isKeyCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Why `key` cannot be a configuration key, or empty when it has the shape of one; checked
// before anything is written, so a malformed key never grows the document.
std::string keyShapeProblem(const std::string& key) {
  if (key.empty()) return "an empty key";
  if (key.size() > kMaxKeyBytes) {
    return std::to_string(key.size()) + " bytes long (a configuration key has at most " +
           std::to_string(kMaxKeyBytes) + ")";
  }
  std::size_t parts = 1;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    if (c == '.') {
      if (i == 0 || i + 1 == key.size() || key[i + 1] == '.') return "an empty key component";
      ++parts;
    } else if (!isKeyCharacter(c)) {
      return "byte " + std::to_string(i) + " is not a letter, digit, '_' or '.'";
    }
  }
  if (parts > kMaxKeyParts) {
    return std::to_string(parts) + " parts (a configuration key has at most " +
           std::to_string(kMaxKeyParts) + ")";
  }
  return {};
}

}  // namespace

void writeDottedKey(Json& document, const std::string& key, const Json& value) {
  if (const std::string problem = keyShapeProblem(key); !problem.empty()) {
    throw ConfigError(problem);
  }
  Json* node = &document;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!node->is_object()) {
      if (!node->is_null()) {
        throw ConfigError((start == 0 ? "the configuration" : key.substr(0, start - 1)) +
                          " is a value, not a section");
      }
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

void applySetting(Json& document, const std::string& setting) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + setting + "': expected key=value");
  }
  const std::string key = setting.substr(0, eq), text = setting.substr(eq + 1);
  Json value = Json::parse(text, nullptr, false);
  if (value.is_discarded() || value.is_object() || value.is_array()) value = text;
  try {
    writeDottedKey(document, key, value);
  } catch (const ConfigError& e) {
    throw ConfigError("--set " + key + ": " + e.what());
  }
}

}  // namespace hsvsim::config
