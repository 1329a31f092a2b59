#include "tlm/statistics.h"

namespace hsvsim::mem {
namespace {

void collect(const sc_core::sc_object* object, std::vector<ModuleStatistics>& out) {
  if (const auto* source = dynamic_cast<const StatisticsSource*>(object)) {
    out.push_back({object->name(), source->statistics()});
  }
  for (const sc_core::sc_object* child : object->get_child_objects()) collect(child, out);
}

}  // namespace

std::vector<ModuleStatistics> collectStatistics() {
  std::vector<ModuleStatistics> out;
  for (const sc_core::sc_object* top : sc_core::sc_get_top_level_objects()) collect(top, out);
  return out;
}

nlohmann::ordered_json statisticsJson(const std::vector<ModuleStatistics>& stats) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const ModuleStatistics& m : stats) {
    nlohmann::ordered_json entries = nlohmann::ordered_json::object();
    for (const Statistic& s : m.entries) {
      entries[s.name] = {{"value", s.value}, {"unit", s.unit}, {"description", s.description}};
    }
    j[m.module] = std::move(entries);
  }
  return j;
}

}  // namespace hsvsim::mem
