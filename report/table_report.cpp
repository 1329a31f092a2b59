#include "report/table_report.h"

#include <cstdio>
#include <functional>
#include <vector>

#include "golden/table1.h"
#include "report/csv_table.h"
#include "report/report_format.h"

namespace hsvsim::report {

using testbench::AlgorithmRun;
using testbench::GoldenRun;
namespace {

struct RowDef {
  const char* label;
  const char* csv_key;
  std::function<double(const golden::Table1Row&, const golden::Counters&)> value;
  double scale;  // divisor for display
};

const std::vector<RowDef>& rows() {
  static const std::vector<RowDef> defs = {
      {"Stencil BW in shadow pass (MB)", "stencil_shadow_mb",
       [](const auto& r, const auto&) { return r.stencil_shadow_bytes; }, 1e6},
      {"Z-buffer BW in shadow pass (MB)", "z_shadow_mb",
       [](const auto& r, const auto&) { return r.z_shadow_bytes; }, 1e6},
      {"Stencil BW in lighting pass (MB)", "stencil_lighting_mb",
       [](const auto& r, const auto&) { return r.stencil_lighting_bytes; }, 1e6},
      {"PSV accesses, on chip (MB)", "psv_mb",
       [](const auto& r, const auto&) { return r.psv_bytes; }, 1e6},
      {"Delay stream BW (MB)", "delay_stream_mb",
       [](const auto& r, const auto&) { return r.delay_stream_bytes; }, 1e6},
      {"Total bandwidth (MB)", "total_mb", [](const auto& r, const auto&) { return r.total_bytes; },
       1e6},
      {"#Pixels in shadow pass (M)", "pixels_m",
       [](const auto& r, const auto&) { return r.pixels_processed; }, 1e6},
      {"Boundary tiles", "tiles_boundary",
       [](const auto&, const auto& c) { return static_cast<double>(c.tiles_boundary); }, 1},
      {"Lit tiles", "tiles_lit",
       [](const auto&, const auto& c) { return static_cast<double>(c.tiles_lit); }, 1},
      {"Shadow tiles", "tiles_shadow",
       [](const auto&, const auto& c) { return static_cast<double>(c.tiles_shadow); }, 1},
      {"Tiles skipped by FS", "tiles_fs_skipped",
       [](const auto&, const auto& c) { return static_cast<double>(c.tiles_fs_skipped); }, 1},
  };
  return defs;
}

golden::AccessSizes sizesOf(const GoldenRun& run) {
  golden::AccessSizes s;
  s.z_compression = run.z_compression;
  return s;
}

// Per-frame average row of one algorithm.
golden::Table1Row averageRow(const GoldenRun& run, const AlgorithmRun& a) {
  golden::Table1Row r = golden::table1Row(a.total, sizesOf(run));
  const double n = run.frame_indices.empty() ? 1.0 : static_cast<double>(run.frame_indices.size());
  for (double* v : {&r.stencil_shadow_bytes, &r.z_shadow_bytes, &r.stencil_lighting_bytes,
                    &r.psv_bytes, &r.delay_stream_bytes, &r.total_bytes, &r.pixels_processed}) {
    *v /= n;
  }
  return r;
}

golden::Counters averageCounters(const GoldenRun& run, const AlgorithmRun& a) {
  golden::Counters c = a.total;
  const std::uint64_t n = run.frame_indices.empty() ? 1 : run.frame_indices.size();
  golden::forEachCounter(c, [&](const char*, golden::CounterUnit, const char*, std::uint64_t& v) {
    v = (v + n / 2) / n;
  });
  return c;
}

const AlgorithmRun* find(const GoldenRun& run, golden::Algorithm alg) {
  for (const auto& a : run.algorithms) {
    if (a.algorithm == alg) return &a;
  }
  return nullptr;
}

}  // namespace

std::string formatTable1Report(const GoldenRun& run) {
  std::string out;
  char line[256];
  std::snprintf(
      line, sizeof line,
      "hsvsim golden model: %s\n%zu frame(s) at %ux%u, %ux%u tiles, Z compression %.0f%%\n"
      "Per-frame averages; MB = 10^6 bytes.\n\n",
      run.source.c_str(), run.frame_indices.size(), run.width, run.height, run.tile_size,
      run.tile_size, run.z_compression * 100.0);
  out += line;
  std::snprintf(line, sizeof line, "%-34s", "Algorithm");
  out += line;
  for (const auto& a : run.algorithms) {
    std::snprintf(line, sizeof line, "%12s",
                  std::string(golden::algorithmLabel(a.algorithm)).c_str());
    out += line;
  }
  out += "\n";
  for (const RowDef& row : rows()) {
    std::snprintf(line, sizeof line, "%-34s", row.label);
    out += line;
    for (const auto& a : run.algorithms) {
      const double v = row.value(averageRow(run, a), averageCounters(run, a)) / row.scale;
      std::snprintf(line, sizeof line, "%12s", formatValue(v).c_str());
      out += line;
    }
    out += "\n";
  }
  const AlgorithmRun* bf = find(run, golden::Algorithm::BruteForce);
  const AlgorithmRun* db = find(run, golden::Algorithm::DepthBounds);
  auto ratioRow = [&](const char* label, const AlgorithmRun* ref, bool pixels) {
    if (!ref) return;
    std::snprintf(line, sizeof line, "%-34s", label);
    out += line;
    const auto r = averageRow(run, *ref);
    for (const auto& a : run.algorithms) {
      const auto v = averageRow(run, a);
      std::snprintf(line, sizeof line, "%12s",
                    (pixels ? ratio(r.pixels_processed, v.pixels_processed)
                            : ratio(r.total_bytes, v.total_bytes))
                        .c_str());
      out += line;
    }
    out += "\n";
  };
  ratioRow("Ratio in bandwidth (vs BF)", bf, false);
  ratioRow("Ratio in #processed pixels (vs BF)", bf, true);
  ratioRow("Ratio in bandwidth (vs DB)", db, false);
  ratioRow("Ratio in #processed pixels (vs DB)", db, true);
  std::snprintf(line, sizeof line, "%-34s", "Shadow mask vs BF");
  out += line;
  for (const auto& a : run.algorithms) {
    const std::uint64_t m = a.totalMismatches();
    std::snprintf(line, sizeof line, "%12s",
                  m == 0 ? "identical" : (std::to_string(m) + " px off").c_str());
    out += line;
  }
  out += "\n";
  return out;
}

std::string formatTable1Csv(const GoldenRun& run) {
  std::vector<std::string> columns{"algorithm", "frames"};
  for (const RowDef& row : rows()) columns.emplace_back(row.csv_key);
  columns.emplace_back("mask_mismatches");
  CsvTable table(std::move(columns));
  for (const auto& a : run.algorithms) {
    table.startRow();
    table.set("algorithm", std::string(golden::algorithmKey(a.algorithm)));
    table.set("frames", std::to_string(run.frame_indices.size()));
    for (const RowDef& row : rows()) {
      table.setNumber(row.csv_key,
                      row.value(averageRow(run, a), averageCounters(run, a)) / row.scale);
    }
    table.set("mask_mismatches", std::to_string(a.totalMismatches()));
  }
  return table.text();
}

}  // namespace hsvsim::report
