#include "report/stats_writer.h"

#include <nlohmann/json.hpp>

namespace hsvsim::report {

using testbench::AlgorithmRun;
using testbench::GoldenRun;

std::string formatStatsJson(const GoldenRun& run) {
  nlohmann::ordered_json j;
  j["model"] = "golden";
  j["source"] = run.source;
  j["width"] = run.width;
  j["height"] = run.height;
  j["tile_size"] = run.tile_size;
  j["z_compression"] = run.z_compression;
  j["frames"] = run.frame_indices;
  nlohmann::ordered_json algorithms = nlohmann::ordered_json::object();
  for (const AlgorithmRun& a : run.algorithms) {
    nlohmann::ordered_json counters = nlohmann::ordered_json::object();
    golden::Counters total = a.total;
    golden::forEachCounter(total, [&](const char* name, golden::CounterUnit unit,
                                      const char* description, std::uint64_t& value) {
      nlohmann::ordered_json entry;
      entry["unit"] = golden::unitName(unit);
      entry["description"] = description;
      entry["total"] = value;
      counters[name] = std::move(entry);
    });
    for (golden::Counters frame : a.per_frame) {
      golden::forEachCounter(
          frame, [&](const char* name, golden::CounterUnit, const char*, std::uint64_t& value) {
            counters[name]["per_frame"].push_back(value);
          });
    }
    nlohmann::ordered_json alg;
    alg["label"] = golden::algorithmLabel(a.algorithm);
    alg["mask_mismatches_vs_bf"] = a.mask_mismatches;
    alg["counters"] = std::move(counters);
    algorithms[std::string(golden::algorithmKey(a.algorithm))] = std::move(alg);
  }
  j["algorithms"] = std::move(algorithms);
  return j.dump(2) + "\n";
}

}  // namespace hsvsim::report
