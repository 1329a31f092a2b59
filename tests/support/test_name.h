#pragma once
// A parameter as a GoogleTest name: letters, digits and '_' only (scene names hold '-').

#include <cctype>
#include <string>

namespace hsvsim::test {

inline std::string testNameOf(std::string text) {
  for (char& c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return text;
}

}  // namespace hsvsim::test
