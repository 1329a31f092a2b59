#pragma once
// A sweep specification (docs/exploration.md) and the points it expands to. A spec names a
// base configuration, the scenes, the algorithms and axes; the points are the product of
// the scene list and every axis, where one axis may zip several keys that change together.

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/input_error.h"
#include "golden/algorithm.h"
#include "testbench/frame_source.h"

namespace hsvsim::sweep {

// A spec that cannot be read or expanded; the message names the file and the key.
class SweepSpecError : public config::InputError {
 public:
  using config::InputError::InputError;
};

// nlohmann::json's move asserts its invariant, which clang-tidy reads as a possible throw.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct SweepPoint {
  std::size_t index = 0;
  // The value of every axis at this point, in the spec's order: "scene" first, then each
  // axis key (configuration keys, "frames", "resolution", "algorithm").
  std::vector<std::pair<std::string, nlohmann::json>> axis_values;
  testbench::InputOptions input;
  std::vector<golden::Algorithm> algorithms;
  nlohmann::json config_document;  // the base configuration with the point's keys applied
  bool bottleneck = false;         // the spec's "bottleneck": the point's bottleneck study too

  // {"axis key": value, ...}, as the sweep's index records the point.
  nlohmann::json axes() const;
};

struct SweepSpec {
  std::string path;
  std::size_t point_count = 0;         // the product's size
  std::vector<SweepPoint> points;      // every point, or the one asked for
  std::vector<std::string> axis_keys;  // the columns axis_values fill, in order
};

// Checks one configuration key of a spec's `set` or axes with one of its values, as --set's
// key and value are checked (config::checkParameterValue); throws config::ConfigError. Without one,
// only the key's shape is checked (config::writeDottedKey).
using ConfigKeyCheck = std::function<void(const std::string& key, const nlohmann::json& value)>;

// The most points a spec may expand to (docs/limits.md).
inline constexpr std::size_t kMaxSweepPoints = 100000;

// Reads and expands a spec; relative paths in it (the base configuration, scene files) are
// relative to the spec's directory. Throws SweepSpecError.
SweepSpec loadSweepSpec(const std::string& path, const ConfigKeyCheck& check = {});

// Reads a spec and expands only its point `index` (a sweep's task runs one point: expanding
// the whole product for it would cost as much as the sweep's driver). Throws SweepSpecError,
// also when the spec has no such point.
SweepSpec loadSweepPoint(const std::string& path, std::size_t index,
                         const ConfigKeyCheck& check = {});

}  // namespace hsvsim::sweep
