#pragma once
// Statistics of the memory system's modules: each entry has a name, a unit and a
// description (docs/cli.md). Modules implement StatisticsSource; collectStatistics walks the
// SystemC object tree and gathers every source's entries under its hierarchical name.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>

namespace hsvsim::mem {

struct Statistic {
  std::string name;
  std::string unit;
  std::string description;
  double value = 0.0;
};

class StatisticsSource {
 public:
  virtual ~StatisticsSource() = default;
  virtual std::vector<Statistic> statistics() const = 0;
};

struct ModuleStatistics {
  std::string module;  // hierarchical name
  std::vector<Statistic> entries;
};

// Every StatisticsSource in the hierarchy below (and including) the top-level objects.
std::vector<ModuleStatistics> collectStatistics();

// {"<module>": {"<name>": {"value", "unit", "description"}}}
nlohmann::ordered_json statisticsJson(const std::vector<ModuleStatistics>& stats);

}  // namespace hsvsim::mem
