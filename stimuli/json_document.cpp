#include "stimuli/json_document.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "stimuli/input_error.h"
#include "stimuli/input_file.h"

namespace hsvsim::stimuli {
namespace {

using Json = nlohmann::json;

// Control characters in a message shown as <U+00XX>, so that a NUL cannot cut it short.
std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char code[10];
      std::snprintf(code, sizeof code, "<U+%04X>", u);
      out += code;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

// The byte offset where nesting first goes deeper than kMaxJsonDepth, if it does: brackets
// counted outside strings, in one pass that nothing deep can overflow.
std::optional<std::size_t> tooDeep(std::string_view text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

// A SAX pass that builds nothing: it finds the first error and where it is.
class Checker : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t where, const std::string&, const Json::exception& e) override {
    std::string_view what(e.what());
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." -> the reason.
    if (const auto bracket = what.find("] "); bracket != std::string_view::npos) {
      what.remove_prefix(bracket + 2);
    }
    if (const auto colon = what.find(": ");
        what.rfind("parse error", 0) == 0 && colon != std::string_view::npos) {
      what.remove_prefix(colon + 2);
    }
    position = where;
    reason = printable(what);
    return false;
  }

  std::size_t position = 0;
  std::string reason = "not valid JSON";
};

// "line:column" of byte `position` (1-based), clamped to the text.
std::string lineAndColumn(std::string_view text, std::size_t position) {
  position = std::min(position, text.size());
  const std::string_view before = text.substr(0, position);
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t last_newline = before.rfind('\n');
  const std::size_t column =
      last_newline == std::string_view::npos ? position + 1 : position - last_newline;
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

Json parseJsonDocument(std::string_view text, const std::string& path) {
  auto fail = [&](std::size_t position, const std::string& what) {
    throw InputError(path + ":" + lineAndColumn(text, position) + ": " + what);
  };
  // nlohmann's lexer takes a NUL for the end of the input; name it rather than "unexpected end".
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    fail(nul, "a NUL byte, which JSON text cannot hold");
  }
  if (const auto deep = tooDeep(text)) {
    fail(*deep, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  Checker checker;
  if (!Json::sax_parse(text.begin(), text.end(), &checker)) {
    fail(checker.position, "not valid JSON: " + checker.reason);
  }
  return Json::parse(text.begin(), text.end());
}

Json loadJsonFile(const std::string& path) {
  return parseJsonDocument(readInputFile(path, kMaxJsonFileBytes), path);
}

}  // namespace hsvsim::stimuli
