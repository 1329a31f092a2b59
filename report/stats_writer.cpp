#include "report/stats_writer.h"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

namespace hsvsim::report {
namespace {

using testbench::AlgorithmRun;
using testbench::GoldenRun;
using testbench::TlmAlgorithmRun;
using testbench::TlmFrame;

// The counters of each frame, as statistics.
std::vector<RunStatistic> counterStatistics(const std::vector<golden::Counters>& frames) {
  std::vector<RunStatistic> out;
  golden::Counters names;
  golden::forEachCounter(names, [&](const char* name, golden::CounterUnit unit,
                                    const char* description, std::uint64_t&) {
    out.push_back({name, golden::unitName(unit), description, {}, 0.0});
  });
  for (golden::Counters frame : frames) {
    std::size_t i = 0;
    golden::forEachCounter(
        frame, [&](const char*, golden::CounterUnit, const char*, std::uint64_t& value) {
          out[i].per_frame.push_back(static_cast<double>(value));
          out[i++].total += static_cast<double>(value);
        });
  }
  return out;
}

nlohmann::ordered_json number(double v) {
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (v >= 0 && v < kExactIntegers && std::floor(v) == v) {
    return static_cast<std::uint64_t>(v);
  }
  return v;
}

}  // namespace

std::vector<RunStatistic> goldenStatistics(const AlgorithmRun& run) {
  std::vector<RunStatistic> out = counterStatistics(run.per_frame);
  RunStatistic mismatches{
      "mask_mismatches_vs_bf", "pixels", "pixels whose shadow mask differs from BF's", {}, 0.0};
  for (const std::uint64_t m : run.mask_mismatches) {
    mismatches.per_frame.push_back(static_cast<double>(m));
    mismatches.total += static_cast<double>(m);
  }
  out.push_back(std::move(mismatches));
  return out;
}

std::vector<RunStatistic> tlmStatistics(const TlmAlgorithmRun& run) {
  std::vector<golden::Counters> counters;
  for (const TlmFrame& f : run.frames) counters.push_back(f.counters);
  std::vector<RunStatistic> out = counterStatistics(counters);
  const auto ns = [](const sc_core::sc_time& t) { return t.to_seconds() * 1e9; };
  struct Pass {
    const char* name;
    const char* description;
    sc_core::sc_time modules::FrameTimes::*from, modules::FrameTimes::*to;
  };
  for (const Pass& p :
       {Pass{"simulated_time.prepass", "simulated time of the depth pre-pass",
             &modules::FrameTimes::begin, &modules::FrameTimes::prepass_end},
        Pass{"simulated_time.shadow", "simulated time of the shadow pass",
             &modules::FrameTimes::prepass_end, &modules::FrameTimes::shadow_end},
        Pass{"simulated_time.lighting", "simulated time of the lighting pass",
             &modules::FrameTimes::shadow_end, &modules::FrameTimes::lighting_end}}) {
    RunStatistic s{p.name, "ns", p.description, {}, 0.0};
    for (const TlmFrame& f : run.frames) s.per_frame.push_back(ns(f.times.*p.to - f.times.*p.from));
    s.total = mem::combineFrames(mem::StatisticKind::Sum, s.per_frame);
    out.push_back(std::move(s));
  }
  // Every module's statistics, in the order the first frame lists them.
  std::map<std::string, std::size_t> index;
  std::vector<mem::StatisticKind> kinds;
  for (const TlmFrame& f : run.frames) {
    for (const mem::SourceStatistics& m : f.statistics) {
      for (const mem::Statistic& e : m.entries) {
        const std::string name = m.module + "." + e.name;
        auto [at, added] = index.try_emplace(name, out.size());
        if (added) {
          out.push_back({name, e.unit, e.description, {}, 0.0});
          kinds.resize(out.size(), mem::StatisticKind::Sum);
          kinds[at->second] = e.kind;
        }
        out[at->second].per_frame.push_back(e.value);
      }
    }
  }
  for (const auto& [name, i] : index) out[i].total = mem::combineFrames(kinds[i], out[i].per_frame);
  return out;
}

nlohmann::ordered_json statisticsJson(const std::vector<RunStatistic>& statistics) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const RunStatistic& s : statistics) {
    nlohmann::ordered_json per_frame = nlohmann::ordered_json::array();
    for (const double v : s.per_frame) per_frame.push_back(number(v));
    j[s.name] = {{"unit", s.unit},
                 {"description", s.description},
                 {"per_frame", std::move(per_frame)},
                 {"total", number(s.total)}};
  }
  return j;
}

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
    algorithms[std::string(golden::algorithmKey(a.algorithm))] = {
        {"label", golden::algorithmLabel(a.algorithm)},
        {"statistics", statisticsJson(goldenStatistics(a))}};
  }
  j["algorithms"] = std::move(algorithms);
  return j.dump(2) + "\n";
}

}  // namespace hsvsim::report
