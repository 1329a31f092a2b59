#pragma once
// The error every configuration reader throws: the message names the key at fault.

#include <stdexcept>

namespace hsvsim::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hsvsim::config
