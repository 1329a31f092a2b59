#pragma once
// The base of every error about malformed input (streams, scenes, models): the command
// line reports them as usage errors, apart from failures to write output.

#include <stdexcept>

namespace hsvsim::config {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hsvsim::config
