#pragma once
// Input quoted in a message, made printable: every control character shown as <U+00XX>, so
// that a NUL (which a JSON string may hold as \u0000) cannot cut the message short where it
// is printed.

#include <string>
#include <string_view>

namespace hsvsim::config {

std::string printableText(std::string_view text);

}  // namespace hsvsim::config
