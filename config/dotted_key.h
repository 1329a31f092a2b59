#pragma once
// Keys of a configuration document ("cache.psv.size_bytes"): their shape, the one function
// that writes a dotted key into a document, and --set's "key=value" (docs/configuration.md).

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config_error.h"

namespace hsvsim::config {

// The shape every configuration key has: at most this many dot-separated parts, each
// non-empty, of at most kMaxKeyBytes bytes in all, of letters, digits and '_' (docs/limits.md).
// No parameter comes near: the longest has 3 parts and 33 bytes.
inline constexpr std::size_t kMaxKeyParts = 8;
inline constexpr std::size_t kMaxKeyBytes = 128;

// Writes `value` at the dotted `key` ("cache.psv.size_bytes") of a configuration document,
// making the sections it passes through: the one writer for --set and a sweep spec's keys.
// Throws ConfigError when the key does not have the shape above or passes through a value
// that is not a section; the message does not repeat the key, which its caller names.
void writeDottedKey(nlohmann::json& document, const std::string& key, const nlohmann::json& value);

// Applies "a.b.c=value" to a configuration document; the value is parsed as JSON when it
// can be (numbers, true, false), as a string otherwise. Throws ConfigError when malformed.
void applySetting(nlohmann::json& document, const std::string& setting);

}  // namespace hsvsim::config
