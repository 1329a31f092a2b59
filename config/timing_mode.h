#pragma once
// How the memory system is timed (pipeline.timing, docs/hardware.md): loosely timed
// (b_transport with annotated delays and temporal decoupling, the fast mode) or
// approximately timed (nb_transport with the base protocol's four phases, request queues
// and back-pressure, the accurate mode).

#include <optional>
#include <string>
#include <vector>

namespace hsvsim::config {

enum class TimingMode { LooselyTimed, ApproximatelyTimed };

inline std::optional<TimingMode> timingModeNamed(const std::string& name) {
  if (name == "lt") return TimingMode::LooselyTimed;
  if (name == "at") return TimingMode::ApproximatelyTimed;
  return std::nullopt;
}

inline std::vector<std::string> timingModeNames() {
  return {"lt", "at"};
}

inline std::string timingModeName(TimingMode mode) {
  return mode == TimingMode::LooselyTimed ? "lt" : "at";
}

}  // namespace hsvsim::config
