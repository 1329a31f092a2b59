#pragma once
// The error every stream reader throws: the message names the file and the line (text)
// or the record and byte offset (binary).

#include <stdexcept>

#include <string>
#include "config/input_error.h"

namespace hsvsim::stimuli {

class StreamError : public config::InputError {
 public:
  using config::InputError::InputError;
};

}  // namespace hsvsim::stimuli
