#include "sweep/sweep_results.h"

#include <filesystem>
#include <iterator>
#include <utility>

#include "golden/counters.h"
#include "tlm/traffic_class.h"

namespace hsvsim::sweep {
namespace {

using Json = nlohmann::json;

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string text(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// Stage 1's waits over the point's run (all its frames): the time it was stalled and the
// volumes it waited for a free PSV buffer (the pool's stalls); empty for algorithms without
// Stage 1.
constexpr const char* kStage1Columns[] = {"stage1_stalled_ns", "stage1_psv_stall_volumes"};

std::string stage1Columns(const Json& modules, const std::string& algorithm) {
  std::string out;
  for (const auto& [module, stat] :
       {std::pair{".stage1", "stalled_time"}, std::pair{".psv_pool", "stalls"}}) {
    const Json m = modules.value(algorithm + module, Json::object());
    out += "," + (m.contains(stat) ? text(m[stat]["value"]) : std::string());
  }
  return out;
}

}  // namespace

// A point's status column.
const char* statusName(PointState s) {
  switch (s) {
    case PointState::Done:
      return "done";
    case PointState::Failed:
      return "failed";
    default:
      return "not run";
  }
}

std::string formatSweepResults(const std::filesystem::path& dir, const SweepIndex& index) {
  const std::vector<std::string> counters = golden::counterNames();
  // Frames, resolution and algorithm have their own columns, as run, axes or not.
  std::vector<std::string> axis_keys;
  for (const std::string& k : index.axis_keys) {
    if (k != "frames" && k != "resolution" && k != "algorithm") axis_keys.push_back(k);
  }
  std::string out = "point,id,status,exit_code";
  for (const std::string& k : axis_keys) out += "," + csvField(k);
  out +=
      ",frames,resolution,algorithm,frame,bit_exact,bound_by,simulated_prepass_ns,"
      "simulated_shadow_ns,"
      "simulated_lighting_ns,volumes_overflowed";
  for (std::size_t c = 0; c < mem::kTrafficClassCount; ++c) {
    const std::string cls(mem::trafficClassName(static_cast<mem::TrafficClass>(c)));
    out += ",dram_" + cls + "_read,dram_" + cls + "_written";
  }
  out += ",dram_bytes_total";
  for (const std::string& name : counters) out += "," + name;
  for (const char* name : kStage1Columns) out += std::string(",") + name;
  out += ",error\n";

  for (const IndexedPoint& p : index.points) {
    const PointRecord record = readPointRecord(dir, p);
    if (record.state == PointState::Damaged) {
      throw SweepStateError(record.error + "; hsvsim sweep --resume runs point " +
                            std::to_string(p.index) + " again");
    }
    const bool run = record.state != PointState::NotRun;
    std::string lead = std::to_string(p.index) + "," + p.id + "," + statusName(record.state) + "," +
                       (run ? std::to_string(record.exit_code) : "");
    for (const std::string& k : axis_keys) lead += "," + csvField(text(p.axes[k]));
    lead += "," + csvField(p.frames) + "," + csvField(p.resolution);
    const std::string error = run ? csvField(record.error) : "";
    const Json stats = record.state == PointState::Done ? readPointStats(dir, p) : Json();
    if (!stats.is_object()) {
      out += lead + ",,,,,,,,";
      const std::size_t columns =
          2 * mem::kTrafficClassCount + 1 + counters.size() + std::size(kStage1Columns);
      for (std::size_t c = 0; c < columns; ++c) out += ",";
      out += "," + error + "\n";
      continue;
    }
    const std::uint64_t first_frame = p.first_frame;
    for (const auto& [algorithm, a] : stats["algorithms"].items()) {
      const Json& frames = a["frames"];
      for (std::size_t f = 0; f < frames.size(); ++f) {
        const Json& fr = frames[f];
        std::string row = lead + "," + algorithm + "," + std::to_string(first_frame + f) + "," +
                          (a["bit_exact"].get<bool>() ? "1" : "0") + "," +
                          csvField(text(a["bound_by"]));
        for (const char* phase : {"prepass", "shadow", "lighting"}) {
          row += "," + text(fr["simulated_ns"][phase]);
        }
        row += "," + text(fr["volumes_overflowed"]);
        std::uint64_t total = 0;
        for (std::size_t c = 0; c < mem::kTrafficClassCount; ++c) {
          const Json& bytes =
              fr["dram_bytes"]
                [std::string(mem::trafficClassName(static_cast<mem::TrafficClass>(c)))];
          row += "," + text(bytes["read"]) + "," + text(bytes["written"]);
          total += bytes["read"].get<std::uint64_t>() + bytes["written"].get<std::uint64_t>();
        }
        row += "," + std::to_string(total);
        for (const std::string& name : counters) row += "," + text(fr["counters"][name]);
        row += stage1Columns(stats["modules"], algorithm);
        out += row + ",\n";
      }
    }
  }
  return out;
}

}  // namespace hsvsim::sweep
