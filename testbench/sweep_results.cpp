#include "testbench/sweep_results.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include "golden/counters.h"
#include "tlm/traffic_class.h"

namespace hsvsim::testbench {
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

std::vector<std::string> counterNames() {
  std::vector<std::string> names;
  golden::Counters c;
  golden::forEachCounter(c, [&](const char* name, golden::CounterUnit, const char*,
                                std::uint64_t&) { names.emplace_back(name); });
  return names;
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

Json readSweepFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Json();
  std::stringstream s;
  s << in.rdbuf();
  Json j = Json::parse(s.str(), nullptr, false);
  return j.is_discarded() ? Json() : j;
}

std::string formatSweepResults(const std::string& dir, const Json& index) {
  const std::vector<std::string> counters = counterNames();
  // Frames, resolution and algorithm have their own columns, as run, axes or not.
  std::vector<std::string> axis_keys;
  for (const Json& k : index["axis_keys"]) {
    if (k != "frames" && k != "resolution" && k != "algorithm") {
      axis_keys.push_back(k.get<std::string>());
    }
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

  for (const Json& p : index["points"]) {
    const std::filesystem::path point_dir =
        std::filesystem::path(dir) / "points" / p["id"].get<std::string>();
    const Json marker = readSweepFile(point_dir / "point.json");
    const std::string status = marker.is_object() ? text(marker["status"]) : "not run";
    std::string lead = text(p["index"]) + "," + text(p["id"]) + "," + status + "," +
                       (marker.is_object() ? text(marker["exit_code"]) : "");
    for (const std::string& k : axis_keys) lead += "," + csvField(text(p["axes"].value(k, Json())));
    lead += "," + csvField(text(p["frames"])) + "," + csvField(text(p["resolution"]));
    const std::string error = marker.is_object() ? csvField(text(marker["error"])) : "";
    const Json stats = status == "done" ? readSweepFile(point_dir / "stats.json") : Json();
    if (!stats.is_object()) {
      out += lead + ",,,,,,,,";
      const std::size_t columns =
          2 * mem::kTrafficClassCount + 1 + counters.size() + std::size(kStage1Columns);
      for (std::size_t c = 0; c < columns; ++c) out += ",";
      out += "," + error + "\n";
      continue;
    }
    const std::uint64_t first_frame = p["first_frame"].get<std::uint64_t>();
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

}  // namespace hsvsim::testbench
