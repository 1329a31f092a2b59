#pragma once
// Reading typed fields of a JSON configuration document, with errors that name the key
// (docs/configuration.md). Shared by every section's reader.

#include <initializer_list>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "tlm/memory_config.h"

namespace hsvsim::mem::config {

[[noreturn]] inline void fail(const std::string& key, const std::string& what) {
  throw ConfigError(key + ": " + what);
}

inline void checkKeys(const nlohmann::json& object, const std::string& path,
                      std::initializer_list<const char*> known) {
  if (!object.is_object()) fail(path, "expected an object");
  for (const auto& [key, value] : object.items()) {
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (!found) fail(path + "." + key, "unknown key");
  }
}

template <typename T>
void readUnsigned(const nlohmann::json& object, const std::string& path, const char* key, T& out) {
  const auto it = object.find(key);
  if (it == object.end()) return;
  if (!it->is_number_unsigned() ||
      it->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
    fail(path + "." + key, "expected an unsigned integer");
  }
  out = it->get<T>();
}

inline void readDouble(const nlohmann::json& object, const std::string& path, const char* key,
                       double& out) {
  const auto it = object.find(key);
  if (it == object.end()) return;
  if (!it->is_number()) fail(path + "." + key, "expected a number");
  out = it->get<double>();
}

inline void readBool(const nlohmann::json& object, const std::string& path, const char* key,
                     bool& out) {
  const auto it = object.find(key);
  if (it == object.end()) return;
  if (!it->is_boolean()) fail(path + "." + key, "expected true or false");
  out = it->get<bool>();
}

}  // namespace hsvsim::mem::config
