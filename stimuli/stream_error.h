#pragma once
// The error every stream reader throws: the message names the file and the line (text)
// or the record and byte offset (binary).

#include <stdexcept>
#include <string>

namespace hsvsim::stimuli {

class StreamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hsvsim::stimuli
