#pragma once
// JSON documents of hsvsim's inputs (scene descriptions, configurations, the JSON of a glTF
// model), parsed with a bound on nesting depth and with errors that name the file, line and
// column: a number out of double range, a NUL byte or nesting too deep is an InputError,
// never an exception the caller has to know about.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "config/printable_text.h"

namespace hsvsim::config {

// Deeper nesting is refused before any consumer sees the document: a recursive consumer
// (tinygltf's `extras`) would otherwise overflow the stack. docs/limits.md.
inline constexpr int kMaxJsonDepth = 256;

// Parses `text` read from `path`; throws InputError "path:line:column: ..." when it is not
// valid JSON, holds a number a double cannot represent, or nests deeper than kMaxJsonDepth.
nlohmann::json parseJsonDocument(std::string_view text, const std::string& path);

// parseJsonDocument's checks without building the document, for a reader that builds it its
// own way (skipping parts as they are parsed).
void checkJsonDocument(std::string_view text, const std::string& path);

// readInputFile within kMaxJsonFileBytes, then parseJsonDocument.
nlohmann::json loadJsonFile(const std::string& path);

}  // namespace hsvsim::config
