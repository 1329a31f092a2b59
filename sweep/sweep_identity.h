#pragma once
// What determines a sweep point's result, and the point's name from it: the hsvsim build
// (the executable's bytes), the full resolved configuration, the scene description, the
// bytes of every model and buffer it loads, the frames, the resolution and the algorithms.
// A point whose inputs change gets a new name, so a resumed sweep runs it again.

#include <map>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "sweep/sweep_spec.h"

namespace hsvsim::sweep {

// nlohmann::json's move asserts its invariant, which clang-tidy reads as a possible throw.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct PointIdentity {
  nlohmann::json inputs;  // canonical: the same inputs give the same text
  std::string id;         // the first 16 hex digits of the inputs' SHA-256
};

// Identifies the points of one sweep; each scene and its models are read once.
class PointIdentifier {
 public:
  // build_hash: what identifies the hsvsim build (executableHash()).
  explicit PointIdentifier(std::string build_hash) : build_hash_(std::move(build_hash)) {}

  // Throws config::InputError when the scene or a model cannot be read. A configuration
  // that does not resolve is identified by its document, so that the point fails on its own.
  PointIdentity identify(const SweepPoint& point);

 private:
  std::string build_hash_;
  std::map<std::string, nlohmann::json> scenes_;  // by the scene as the spec writes it
};

// The SHA-256 of the running executable.
std::string executableHash();

}  // namespace hsvsim::sweep
