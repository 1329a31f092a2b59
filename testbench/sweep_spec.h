#pragma once
// A sweep specification (docs/exploration.md) and the points it expands to. A spec names a
// base configuration, the scenes, the algorithms and axes; the points are the product of
// the scene list and every axis, where one axis may zip several keys that change together.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/algorithm.h"
#include "stimuli/input_error.h"
#include "testbench/frame_source.h"

namespace hsvsim::testbench {

// A spec that cannot be read or expanded; the message names the file and the key.
class SweepSpecError : public stimuli::InputError {
 public:
  using stimuli::InputError::InputError;
};

// nlohmann::json's move asserts its invariant, which clang-tidy reads as a possible throw.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct SweepPoint {
  std::size_t index = 0;
  // The value of every axis at this point, in the spec's order: "scene" first, then each
  // axis key (configuration keys, "frames", "resolution", "algorithm").
  std::vector<std::pair<std::string, nlohmann::json>> axis_values;
  InputOptions input;
  std::vector<golden::Algorithm> algorithms;
  nlohmann::json config_document;  // the base configuration with the point's keys applied
};

struct SweepSpec {
  std::string path;
  std::vector<SweepPoint> points;
  std::vector<std::string> axis_keys;  // the columns axis_values fill, in order
};

// Reads and expands a spec; relative paths in it (the base configuration, scene files) are
// relative to the spec's directory. Throws SweepSpecError.
SweepSpec loadSweepSpec(const std::string& path);

}  // namespace hsvsim::testbench
