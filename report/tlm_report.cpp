#include "report/tlm_report.h"

#include <algorithm>
#include <cstdio>
#include <functional>

#include <nlohmann/json.hpp>

#include "config/build_info.h"
#include "report/csv_table.h"
#include "report/report_format.h"
#include "report/stats_writer.h"
#include "report/timing_accuracy.h"

namespace hsvsim::report {

using testbench::runStatistic;
using testbench::TlmAlgorithmRun;
using testbench::TlmFrame;
namespace {

using mem::TrafficClass;

std::uint64_t classBytes(const TlmFrame& f, TrafficClass c) {
  const auto i = static_cast<std::size_t>(c);
  return f.dram_read[i] + f.dram_written[i];
}

struct Averages {
  double stencil = 0, z = 0, lighting = 0, psv = 0, delay_stream = 0, total = 0, prepass = 0;
  double pixels = 0, frame_ms = 0, shadow_ms = 0, lighting_ms = 0;
  std::uint64_t overflows = 0;
};

Averages averagesOf(const TlmAlgorithmRun& a) {
  Averages v;
  for (const TlmFrame& f : a.frames) {
    v.stencil += static_cast<double>(classBytes(f, TrafficClass::Stencil));
    v.z += static_cast<double>(classBytes(f, TrafficClass::Depth));
    v.lighting += static_cast<double>(classBytes(f, TrafficClass::Lighting));
    v.psv += static_cast<double>(classBytes(f, TrafficClass::Psv));
    v.delay_stream += static_cast<double>(classBytes(f, TrafficClass::DelayStream));
    v.prepass += static_cast<double>(classBytes(f, TrafficClass::DepthPrepass));
    v.pixels += static_cast<double>(f.counters.shadow_pixels_processed);
    v.frame_ms += (f.times.lighting_end - f.times.begin).to_seconds() * 1e3;
    v.shadow_ms += (f.times.shadow_end - f.times.prepass_end).to_seconds() * 1e3;
    v.lighting_ms += (f.times.lighting_end - f.times.shadow_end).to_seconds() * 1e3;
    v.overflows += f.volumes_overflowed;
  }
  const double n = a.frames.empty() ? 1.0 : static_cast<double>(a.frames.size());
  for (double* d : {&v.stencil, &v.z, &v.lighting, &v.psv, &v.delay_stream, &v.prepass, &v.pixels,
                    &v.frame_ms, &v.shadow_ms, &v.lighting_ms}) {
    *d /= n;
  }
  v.total = v.stencil + v.z + v.lighting + v.psv + v.delay_stream;
  return v;
}

std::string percent(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", fraction * 100.0);
  return buf;
}

}  // namespace

RunBound boundOf(const TlmReportInput& in, std::size_t index) {
  const TlmAlgorithmRun& a = in.run->algorithms[index];
  if (a.frames.empty()) return {"-", ""};
  const double elapsed_ns =
      (a.frames.back().times.lighting_end - a.frames.front().times.begin).to_seconds() * 1e9;
  if (elapsed_ns <= 0) return {"-", ""};
  // The unit busy longest (computing or waiting for memory) sets the pace.
  std::string busiest;
  double compute = 0, memory = 0, stalled = 0;
  for (const std::string& unit : a.units) {
    const double c = runStatistic(a, unit, "compute_time");
    const double m = runStatistic(a, unit, "memory_wait_time");
    if (c + m > compute + memory) {
      busiest = unit;
      compute = c;
      memory = m;
      stalled = runStatistic(a, unit, "stalled_time");
    }
  }
  const std::string dram = "memory.dram";
  const double bus =
      runStatistic(a, dram, "data_bus_busy") * 1e9 / (elapsed_ns * in.config->memory.dram.channels);
  const double in_dram = runStatistic(a, dram, "request_time");
  const double contention = in_dram > 0 ? runStatistic(a, dram, "contention_time") / in_dram : 0;
  const double queue = runStatistic(a, busiest, "memory_queue_wait_time");
  const double data = runStatistic(a, busiest, "memory_data_wait_time");
  const std::string shares =
      busiest + " computing " + percent(compute / elapsed_ns) + ", waiting for memory " +
      percent(memory / elapsed_ns) + " (queue " + percent(queue / elapsed_ns) + ", data " +
      percent(data / elapsed_ns) + "), stalled " + percent(stalled / elapsed_ns) +
      " of the time; DRAM bus " + percent(bus) + " busy, its requests waiting behind others " +
      percent(contention) + " of their time";
  // Memory is the limit when its bus is busy or its requests spend two thirds of their time
  // in it waiting for each other (banks and rows, the bus, the controller's queue), as a
  // server about 80% busy under random arrivals does: bandwidth. Otherwise the DRAM idles
  // while the unit waits: latency. (A unit's own bursts of requests alone reach about half.)
  const bool saturated = bus >= 0.5 || contention >= 2.0 / 3.0;
  const char* kind = stalled > compute + memory ? "stalls"
                     : memory > compute         ? (saturated ? "bandwidth" : "memory latency")
                                                : "fill";
  return {kind, shares};
}

RunBound reportedBound(const TlmReportInput& in, std::size_t index) {
  RunBound heuristic = boundOf(in, index);
  if (in.bottleneck == nullptr) return heuristic;
  const PerturbationBound bound =
      perturbationBound(speedupsOf(in.run->algorithms[index], *in.bottleneck));
  return {bound.resource, bound.detail + "; heuristic: " + heuristic.text()};
}

std::string verdictText(const AlgorithmVerdict& v, bool stencil_compared) {
  if (!v.exact()) {
    return "MISMATCH vs golden in " + std::to_string(v.frames_differing) + " of " +
           std::to_string(v.frames_checked) + " frames";
  }
  return stencil_compared ? "bit-exact vs golden" : "shadow mask bit-exact vs golden";
}

std::string formatTlmReport(const TlmReportInput& in) {
  const TlmRun& run = *in.run;
  const config::PipelineConfig& cfg = *in.config;
  std::string out;
  char line[512];
  const std::size_t frames = run.algorithms.empty() ? 0 : run.algorithms[0].frames.size();
  std::snprintf(line, sizeof line,
                "hsvsim TLM model: %s\n%zu frame(s) at %ux%u, %ux%u tiles, DRAM %s, PSV cache "
                "%u B, delay stream %llu B, %u PSV buffers\n"
                "Per-frame averages of the bytes at the DRAM; MB = 10^6 bytes.\n\n",
                in.source.c_str(), frames, in.width, in.height, cfg.frame.tile_size,
                cfg.frame.tile_size, cfg.memory.dram.name.c_str(), cfg.memory.caches.psv.size_bytes,
                static_cast<unsigned long long>(cfg.memory.delay_stream_bytes),
                cfg.memory.psv_buffers);
  out += line;
  std::vector<Averages> avg;
  for (const TlmAlgorithmRun& a : run.algorithms) avg.push_back(averagesOf(a));
  auto row = [&](const char* label, const std::function<std::string(std::size_t)>& cell) {
    std::snprintf(line, sizeof line, "%-36s", label);
    out += line;
    for (std::size_t i = 0; i < run.algorithms.size(); ++i) {
      std::snprintf(line, sizeof line, "%14s", cell(i).c_str());
      out += line;
    }
    out += "\n";
  };
  auto value = [&](double Averages::*field, double scale) {
    return [&, field, scale](std::size_t i) { return formatValue(avg[i].*field / scale); };
  };
  row("Algorithm", [&](std::size_t i) {
    return std::string(golden::algorithmLabel(run.algorithms[i].algorithm));
  });
  row("Stencil BW in shadow pass (MB)", value(&Averages::stencil, 1e6));
  row("Z-buffer BW in shadow pass (MB)", value(&Averages::z, 1e6));
  row("Stencil BW in lighting pass (MB)", value(&Averages::lighting, 1e6));
  row("PSV BW from PSV cache (MB)", value(&Averages::psv, 1e6));
  row("Delay stream BW (MB)", value(&Averages::delay_stream, 1e6));
  row("Total bandwidth (MB)", value(&Averages::total, 1e6));
  row("#Pixels in shadow pass (M)", value(&Averages::pixels, 1e6));
  for (golden::Algorithm ref : {golden::Algorithm::BruteForce, golden::Algorithm::DepthBounds}) {
    const auto it = std::find_if(run.algorithms.begin(), run.algorithms.end(),
                                 [&](const TlmAlgorithmRun& a) { return a.algorithm == ref; });
    if (it == run.algorithms.end()) continue;
    const Averages& r = avg[static_cast<std::size_t>(it - run.algorithms.begin())];
    const std::string label(golden::algorithmLabel(ref));
    row(("Ratio in bandwidth (vs " + label + ")").c_str(),
        [&](std::size_t i) { return ratio(r.total, avg[i].total); });
    row(("Ratio in #processed pixels (vs " + label + ")").c_str(),
        [&](std::size_t i) { return ratio(r.pixels, avg[i].pixels); });
  }
  row("Z pre-pass BW, not in total (MB)", value(&Averages::prepass, 1e6));
  row("Simulated time per frame (ms)", value(&Averages::frame_ms, 1));
  row("  of which shadow pass (ms)", value(&Averages::shadow_ms, 1));
  row("  of which lighting pass (ms)", value(&Averages::lighting_ms, 1));
  out += "  " + timingAccuracyNote(cfg) + "\n";
  row("Delay-stream overflows (volumes)",
      [&](std::size_t i) { return std::to_string(avg[i].overflows); });
  out += "\n";
  if (in.bottleneck != nullptr) out += formatBottleneckTable(run, *in.bottleneck) + "\n";
  for (std::size_t i = 0; i < run.algorithms.size(); ++i) {
    const AlgorithmVerdict& v = in.verdicts[i];
    std::string label(golden::algorithmLabel(run.algorithms[i].algorithm));
    label.resize(std::max<std::size_t>(label.size(), 5), ' ');
    out += label + " " + verdictText(v, in.stencil_compared) + "; bound by " +
           reportedBound(in, i).text() + "\n";
  }
  return out;
}

std::string formatTlmCsv(const TlmReportInput& in) {
  struct Column {
    const char* name;
    double Averages::*field;
    double scale;
  };
  const Column values[] = {
      {"stencil_shadow_mb", &Averages::stencil, 1e6},
      {"z_shadow_mb", &Averages::z, 1e6},
      {"stencil_lighting_mb", &Averages::lighting, 1e6},
      {"psv_mb", &Averages::psv, 1e6},
      {"delay_stream_mb", &Averages::delay_stream, 1e6},
      {"total_mb", &Averages::total, 1e6},
      {"pixels_m", &Averages::pixels, 1e6},
      {"z_prepass_mb", &Averages::prepass, 1e6},
      {"frame_ms", &Averages::frame_ms, 1},
      {"shadow_ms", &Averages::shadow_ms, 1},
      {"lighting_ms", &Averages::lighting_ms, 1},
  };
  // The reference's value over this algorithm's; absent without the reference or a value.
  struct Ratio {
    const char* name;
    golden::Algorithm reference;
    double Averages::*field;
  };
  const Ratio ratios[] = {
      {"bandwidth_ratio_vs_bf", golden::Algorithm::BruteForce, &Averages::total},
      {"pixels_ratio_vs_bf", golden::Algorithm::BruteForce, &Averages::pixels},
      {"bandwidth_ratio_vs_db", golden::Algorithm::DepthBounds, &Averages::total},
      {"pixels_ratio_vs_db", golden::Algorithm::DepthBounds, &Averages::pixels},
  };
  std::vector<std::string> columns{"algorithm", "frames"};
  for (const Column& c : values) columns.emplace_back(c.name);
  columns.insert(columns.end(), {"overflows", "bit_exact"});
  for (const Ratio& r : ratios) columns.emplace_back(r.name);
  CsvTable table(std::move(columns));

  std::vector<Averages> avg;
  for (const TlmAlgorithmRun& a : in.run->algorithms) avg.push_back(averagesOf(a));
  for (std::size_t i = 0; i < in.run->algorithms.size(); ++i) {
    const TlmAlgorithmRun& a = in.run->algorithms[i];
    table.startRow();
    table.set("algorithm", std::string(golden::algorithmKey(a.algorithm)));
    table.set("frames", std::to_string(a.frames.size()));
    for (const Column& c : values) table.setNumber(c.name, avg[i].*c.field / c.scale);
    table.set("overflows", std::to_string(avg[i].overflows));
    table.set("bit_exact", in.verdicts[i].exact() ? "1" : "0");
    for (const Ratio& r : ratios) {
      for (std::size_t ref = 0; ref < avg.size(); ++ref) {
        if (in.run->algorithms[ref].algorithm != r.reference || avg[i].*r.field <= 0) continue;
        table.setNumber(r.name, avg[ref].*r.field / avg[i].*r.field);
      }
    }
  }
  return table.text();
}

std::string formatTlmStatsJson(const TlmReportInput& in) {
  nlohmann::ordered_json j;
  j["model"] = "tlm";
  j[config::kBuildStampKey] = config::buildStamp();
  j["source"] = in.source;
  j["width"] = in.width;
  j["height"] = in.height;
  j["tile_size"] = in.config->frame.tile_size;
  j["frames"] = in.frame_indices;
  j["timing"] = config::timingModeName(in.config->pipeline.timing);
  nlohmann::ordered_json algorithms = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < in.run->algorithms.size(); ++i) {
    const TlmAlgorithmRun& a = in.run->algorithms[i];
    nlohmann::ordered_json alg;
    alg["label"] = golden::algorithmLabel(a.algorithm);
    alg["bit_exact"] = in.verdicts[i].exact();
    if (!in.verdicts[i].exact()) alg["first_difference"] = in.verdicts[i].first_difference;
    const RunBound bound = reportedBound(in, i);
    alg["bound_by"] = bound.kind;
    alg["bound_by_detail"] = bound.detail;
    alg["bound_by_heuristic"] = boundOf(in, i).kind;
    std::vector<RunStatistic> statistics = tlmStatistics(a);
    if (in.bottleneck != nullptr) {
      for (RunStatistic& s : bottleneckStatistics(a, *in.bottleneck))
        statistics.push_back(std::move(s));
    }
    alg["statistics"] = statisticsJson(statistics);
    algorithms[std::string(golden::algorithmKey(a.algorithm))] = std::move(alg);
  }
  j["algorithms"] = std::move(algorithms);
  return j.dump(2) + "\n";
}

}  // namespace hsvsim::report
