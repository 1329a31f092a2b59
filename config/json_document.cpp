#include "config/json_document.h"

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include "config/input_error.h"
#include "config/input_file.h"

namespace hsvsim::config {
namespace {

using Json = nlohmann::json;

// Calls fn(begin, end) for each token of the text in order, in one pass that nothing deep can
// overflow: a string (quotes included, escapes skipped) or any single byte outside strings.
// Returns early with fn's answer once fn returns true.
template <typename Fn>
bool forEachToken(std::string_view text, Fn&& fn) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::size_t end = i + 1;
    if (text[i] == '"') {
      while (end < text.size() && text[end] != '"') end += text[end] == '\\' ? 2 : 1;
      end = std::min(end + 1, text.size());
    }
    if (fn(i, end)) return true;
    i = end - 1;
  }
  return false;
}

// The byte offset where nesting first goes deeper than kMaxJsonDepth, if it does.
std::optional<std::size_t> tooDeep(std::string_view text) {
  int depth = 0;
  std::optional<std::size_t> where;
  forEachToken(text, [&](std::size_t i, std::size_t) {
    const char c = text[i];
    if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) where = i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
    return where.has_value();
  });
  return where;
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
  bool start_object(std::size_t) override {
    open_objects_.emplace_back();
    return true;
  }
  // A key that an object already holds stops the pass: a reader of the document would see
  // only one of the two values, silently.
  bool key(string_t& name) override {
    ++keys_seen_;
    if (open_objects_.back().insert(name).second) return true;
    duplicate_key = name;
    duplicate_ordinal = keys_seen_;
    return false;
  }
  bool end_object() override {
    open_objects_.pop_back();
    return true;
  }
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
    reason = printableText(what);
    return false;
  }

  std::size_t position = 0;
  std::string reason = "not valid JSON";
  std::optional<std::string> duplicate_key;
  std::size_t duplicate_ordinal = 0;  // the duplicate is the document's n-th key, from 1

 private:
  std::vector<std::set<std::string>> open_objects_;
  std::size_t keys_seen_ = 0;
};

// The byte offset of the document's n-th object key (from 1): the n-th string followed by
// a colon.
std::size_t keyOffset(std::string_view text, std::size_t ordinal) {
  std::size_t keys = 0, where = text.size();
  forEachToken(text, [&](std::size_t begin, std::size_t end) {
    if (text[begin] != '"') return false;
    const std::size_t next = text.find_first_not_of(" \t\r\n", end);
    if (next == std::string_view::npos || text[next] != ':' || ++keys != ordinal) return false;
    where = begin;
    return true;
  });
  return where;
}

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

void checkJsonDocument(std::string_view text, const std::string& path) {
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
    if (checker.duplicate_key) {
      fail(keyOffset(text, checker.duplicate_ordinal),
           "key \"" + printableText(*checker.duplicate_key) + "\" appears twice in one object");
    }
    fail(checker.position, "not valid JSON: " + checker.reason);
  }
}

Json parseJsonDocument(std::string_view text, const std::string& path) {
  checkJsonDocument(text, path);
  return Json::parse(text.begin(), text.end());
}

Json loadJsonFile(const std::string& path) {
  return parseJsonDocument(readInputFile(path, kMaxJsonFileBytes), path);
}

}  // namespace hsvsim::config
