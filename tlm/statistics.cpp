#include "tlm/statistics.h"

#include <algorithm>
#include <numeric>

namespace hsvsim::mem {
namespace {

void collect(sc_core::sc_object& object, std::vector<StatisticsSource*>& out) {
  if (auto* source = dynamic_cast<StatisticsSource*>(&object)) out.push_back(source);
  for (sc_core::sc_object* child : object.get_child_objects()) collect(*child, out);
}

}  // namespace

double combineFrames(StatisticKind kind, const std::vector<double>& per_frame) {
  if (per_frame.empty()) return 0.0;
  switch (kind) {
    case StatisticKind::Maximum:
      return *std::max_element(per_frame.begin(), per_frame.end());
    case StatisticKind::Constant:
      return per_frame.back();
    case StatisticKind::Sum:
      break;
  }
  return std::accumulate(per_frame.begin(), per_frame.end(), 0.0);
}

std::vector<StatisticsSource*> statisticsSources(sc_core::sc_object& root) {
  std::vector<StatisticsSource*> out;
  collect(root, out);
  return out;
}

std::vector<SourceStatistics> readStatistics(const sc_core::sc_object& root,
                                             const std::vector<StatisticsSource*>& sources) {
  const std::string prefix = std::string(root.name()) + ".";
  std::vector<SourceStatistics> out;
  out.reserve(sources.size());
  for (const StatisticsSource* source : sources) {
    const auto* object = dynamic_cast<const sc_core::sc_object*>(source);
    std::string name = object ? object->name() : "";
    if (name.compare(0, prefix.size(), prefix) == 0) name.erase(0, prefix.size());
    out.push_back({std::move(name), source->statistics()});
  }
  return out;
}

}  // namespace hsvsim::mem
