#include "sweep/sweep_results.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "config/parameter_table.h"
#include "report/csv_table.h"

namespace hsvsim::sweep {
namespace {

using Json = nlohmann::ordered_json;

std::string text(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// The point's columns before its axes, then after them, before its statistics.
const std::vector<std::string> kLeadColumns{"point", "id", "status", "exit_code"};
// After the statistics: the hsvsim that ran the point, then a failed point's error.
const std::vector<std::string> kTailColumns{"hsvsim_version", "hsvsim_commit", "error"};
const std::vector<std::string> kRowColumns{"frames", "resolution", "timing",   "algorithm",
                                           "frame",  "bit_exact",  "bound_by", "frame_ns"};

// Every statistic any done point has, in the order the points first name them.
std::vector<std::string> statisticColumns(const std::filesystem::path& dir,
                                          const SweepIndex& index) {
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const IndexedPoint& p : index.points) {
    if (readPointRecord(dir, p).state != PointState::Done) continue;
    const Json stats = readPointStats(dir, p);
    for (const auto& [algorithm, a] : stats["algorithms"].items()) {
      for (const auto& [name, s] : a["statistics"].items()) {
        if (seen.insert(name).second) columns.push_back(name);
      }
    }
  }
  return columns;
}

}  // namespace

std::string formatSweepColumns(const std::filesystem::path& dir, const SweepIndex& index) {
  Json columns = Json::object();
  for (const std::string& k : index.axis_keys) {
    if (const config::Parameter* p = config::findParameter(k)) {
      columns[k] = {{"unit", p->unit}, {"description", p->description}};
    }
  }
  columns["frame_ns"] = {{"unit", "ns"}, {"description", "the frame's simulated time"}};
  for (const IndexedPoint& p : index.points) {
    if (readPointRecord(dir, p).state != PointState::Done) continue;
    const Json stats = readPointStats(dir, p);
    for (const auto& [algorithm, a] : stats["algorithms"].items()) {
      for (const auto& [name, s] : a["statistics"].items()) {
        if (!columns.contains(name)) {
          columns[name] = {{"unit", s["unit"]}, {"description", s["description"]}};
        }
      }
    }
  }
  return columns.dump(1) + "\n";
}

std::string formatSweepResults(const std::filesystem::path& dir, const SweepIndex& index) {
  // Frames, resolution and algorithm have their own columns, as run, axes or not.
  std::vector<std::string> axis_keys;
  for (const std::string& k : index.axis_keys) {
    if (k != "frames" && k != "resolution" && k != "algorithm") axis_keys.push_back(k);
  }
  std::vector<std::string> columns = kLeadColumns;
  columns.insert(columns.end(), axis_keys.begin(), axis_keys.end());
  columns.insert(columns.end(), kRowColumns.begin(), kRowColumns.end());
  const std::vector<std::string> statistics = statisticColumns(dir, index);
  const std::set<std::string> fixed(columns.begin(), columns.end());
  for (const std::string& name : statistics) {
    if (fixed.count(name) != 0 ||
        std::find(kTailColumns.begin(), kTailColumns.end(), name) != kTailColumns.end()) {
      throw SweepStateError(dir.string() + ": the statistic " + name +
                            " has the name of another column of results.csv");
    }
  }
  columns.insert(columns.end(), statistics.begin(), statistics.end());
  columns.insert(columns.end(), kTailColumns.begin(), kTailColumns.end());
  report::CsvTable table(std::move(columns));

  for (const IndexedPoint& p : index.points) {
    const PointRecord record = readPointRecord(dir, p);
    if (record.state == PointState::Damaged) {
      throw SweepStateError(record.error + "; hsvsim sweep --resume runs point " +
                            std::to_string(p.index) + " again");
    }
    const bool run = record.state != PointState::NotRun;
    // The point's own fields, in every row it has.
    const auto lead = [&] {
      table.startRow();
      table.set("point", std::to_string(p.index));
      table.set("id", p.id);
      table.set("status", pointStateName(record.state));
      if (run) {
        table.set("exit_code", std::to_string(record.exit_code));
        table.set("hsvsim_version", record.version);
        table.set("hsvsim_commit", record.commit);
      }
      for (const std::string& k : axis_keys) table.set(k, text(p.axes[k]));
      table.set("frames", p.frames);
      table.set("resolution", p.resolution);
      if (run) table.set("error", record.error);
    };
    if (record.state != PointState::Done) {
      lead();
      continue;
    }
    const Json stats = readPointStats(dir, p);
    for (const auto& [algorithm, a] : stats["algorithms"].items()) {
      const Json& values = a["statistics"];
      std::size_t frames = 0;
      for (const auto& [name, s] : values.items()) frames = s["per_frame"].size();
      const std::vector<double> frame_ns = frameTimesNs(values);
      for (std::size_t f = 0; f < frames; ++f) {
        lead();
        table.set("timing", stats["timing"].get<std::string>());
        table.set("algorithm", algorithm);
        table.set("frame", std::to_string(p.first_frame + f));
        table.set("bit_exact", a["bit_exact"].get<bool>() ? "1" : "0");
        table.set("bound_by", text(a["bound_by"]));
        if (f < frame_ns.size()) table.setNumber("frame_ns", frame_ns[f]);
        for (const auto& [name, s] : values.items()) table.set(name, text(s["per_frame"][f]));
      }
    }
  }
  return table.text();
}

}  // namespace hsvsim::sweep
