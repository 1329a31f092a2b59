#pragma once
// The resources a bottleneck study makes twice as good, one at a time (docs/exploration.md,
// "What bounds a frame"): for each, the configuration keys that change and their values,
// derived from the run's own configuration. A resource that cannot be made twice as good
// within its key's range (a unit already at its fastest, a DRAM clock at its limit) says why.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/pipeline_config.h"

namespace hsvsim::sweep {

struct Perturbation {
  std::string resource;  // "psv_cache": its name in the report, stats.json and results.csv
  std::string what;      // "the PSV cache's capacity"
  std::vector<std::pair<std::string, nlohmann::json>> settings;  // key, value
  std::string not_applicable;  // why it is not run; empty when it is
  // "key=value ...", as --set takes them, for the report.
  std::string settingsText() const;
};

// Every resource, in a fixed order, each made twice as good over `config`. The settings
// are checked as a run would check them (config::loadPipelineConfig); a perturbation the
// configuration refuses carries the refusal in not_applicable.
std::vector<Perturbation> perturbationsOf(const config::PipelineConfig& config);

}  // namespace hsvsim::sweep
