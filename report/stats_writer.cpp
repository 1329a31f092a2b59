#include "report/stats_writer.h"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "config/build_info.h"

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

// The simulated time of each pass of each frame.
std::vector<RunStatistic> passStatistics(const TlmAlgorithmRun& run) {
  struct Pass {
    const char* name;
    const char* description;
    sc_core::sc_time modules::FrameTimes::*from, modules::FrameTimes::*to;
  };
  const Pass passes[] = {{"simulated_time.prepass", "simulated time of the depth pre-pass",
                          &modules::FrameTimes::begin, &modules::FrameTimes::prepass_end},
                         {"simulated_time.shadow", "simulated time of the shadow pass",
                          &modules::FrameTimes::prepass_end, &modules::FrameTimes::shadow_end},
                         {"simulated_time.lighting", "simulated time of the lighting pass",
                          &modules::FrameTimes::shadow_end, &modules::FrameTimes::lighting_end}};
  std::vector<RunStatistic> out;
  for (const Pass& p : passes) {
    RunStatistic s{p.name, "ns", p.description, {}, 0.0};
    for (const TlmFrame& f : run.frames) {
      s.per_frame.push_back((f.times.*p.to - f.times.*p.from).to_seconds() * 1e9);
    }
    s.total = mem::combineFrames(mem::StatisticKind::Sum, s.per_frame);
    out.push_back(std::move(s));
  }
  return out;
}

// Every module's statistics as "<module>.<name>", in the order the first frame lists them,
// each total from its frames by its kind.
std::vector<RunStatistic> moduleStatistics(const TlmAlgorithmRun& run) {
  std::vector<RunStatistic> out;
  std::vector<mem::StatisticKind> kinds;
  std::map<std::string, std::size_t> index;
  for (const TlmFrame& f : run.frames) {
    for (const mem::SourceStatistics& m : f.statistics) {
      for (const mem::Statistic& e : m.entries) {
        const std::string name = m.module + "." + e.name;
        const auto [at, added] = index.try_emplace(name, out.size());
        if (added) {
          out.push_back({name, e.unit, e.description, {}, 0.0});
          kinds.push_back(e.kind);
        }
        out[at->second].per_frame.push_back(e.value);
      }
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].total = mem::combineFrames(kinds[i], out[i].per_frame);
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
  for (RunStatistic& s : passStatistics(run)) out.push_back(std::move(s));
  for (RunStatistic& s : moduleStatistics(run)) out.push_back(std::move(s));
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
  j[config::kBuildStampKey] = config::buildStamp();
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
