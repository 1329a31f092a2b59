#include "config/printable_text.h"

#include <cstdio>

namespace hsvsim::config {

std::string printableText(std::string_view text) {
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

}  // namespace hsvsim::config
