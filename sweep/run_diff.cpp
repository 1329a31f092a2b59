#include "sweep/run_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <system_error>
#include <utility>
#include <vector>

#include "config/build_info.h"
#include "config/input_error.h"
#include "config/json_document.h"
#include "sweep/sweep_state.h"

namespace hsvsim::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// What a stats.json says of its inputs, compared before any value.
const char* const kInputKeys[] = {"model",     "source",        "width",  "height",
                                  "tile_size", "z_compression", "frames", "timing"};

bool sameValue(const Json& a, const Json& b, double tolerance) {
  if (!a.is_number() || !b.is_number()) return a == b;
  const double x = a.get<double>(), y = b.get<double>();
  return std::abs(x - y) <= tolerance * std::max(std::abs(x), std::abs(y));
}

template <class J>
std::string shown(const J& v) {
  return v.is_null() ? "none" : v.dump();
}

// "1200 -> 1210 (+0.83%)"
std::string change(const Json& a, const Json& b) {
  std::string s = shown(a) + " -> " + shown(b);
  if (a.is_number() && b.is_number() && a.get<double>() != 0) {
    char relative[32];
    std::snprintf(relative, sizeof relative, " (%+.3g%%)",
                  100 * (b.get<double>() - a.get<double>()) / std::abs(a.get<double>()));
    s += relative;
  }
  return s;
}

// A thing (an algorithm, a statistic, a sweep point) only one side has: a difference.
void onlyOneHas(const std::string& what, bool in_a, DiffResult& result) {
  ++result.compared;
  ++result.differing;
  result.text += what + ": only in " + (in_a ? "A" : "B") + "\n";
}

// The positions of the frames both documents ran, paired by the frame's index.
std::vector<std::pair<std::size_t, std::size_t>> commonFrames(const Json& fa, const Json& fb) {
  std::map<std::uint64_t, std::size_t> at_b;
  for (std::size_t j = 0; j < fb.size(); ++j) at_b[fb[j].get<std::uint64_t>()] = j;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const auto j = at_b.find(fa[i].get<std::uint64_t>());
    if (j != at_b.end()) pairs.emplace_back(i, j->second);
  }
  return pairs;
}

// The keys of two objects: a's in its order, then those only b has.
std::vector<std::string> unionOfKeys(const Json& a, const Json& b) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : a.items()) keys.push_back(k);
  for (const auto& [k, v] : b.items()) {
    if (!a.contains(k)) keys.push_back(k);
  }
  return keys;
}

class StatsDiff {
 public:
  StatsDiff(const std::string& label, const DiffOptions& options, DiffResult& result)
      : prefix_(label.empty() ? "" : label + ": "), options_(options), result_(result) {}

  void inputs(const Json& a, const Json& b) {
    for (const char* key : kInputKeys) {
      if (!a.contains(key) && !b.contains(key)) continue;
      value(key, a.value(key, Json()), b.value(key, Json()));
    }
  }

  void algorithms(const Json& a, const Json& b) {
    frames_ = a["frames"];
    common_ = commonFrames(a["frames"], b["frames"]);
    for (const std::string& name : unionOfKeys(a["algorithms"], b["algorithms"])) {
      if (!a["algorithms"].contains(name) || !b["algorithms"].contains(name)) {
        only("algorithm " + name, a["algorithms"].contains(name));
        continue;
      }
      const Json& x = a["algorithms"][name];
      const Json& y = b["algorithms"][name];
      for (const char* key : {"bit_exact", "bound_by"}) {
        if (x.contains(key) || y.contains(key)) {
          value(name + " " + key, x.value(key, Json()), y.value(key, Json()));
        }
      }
      statistics(name, x["statistics"], y["statistics"]);
    }
  }

 private:
  void difference(const std::string& line) {
    ++result_.differing;
    result_.text += prefix_ + line + "\n";
  }

  void only(const std::string& what, bool in_a) { onlyOneHas(prefix_ + what, in_a, result_); }

  void value(const std::string& what, const Json& a, const Json& b) {
    ++result_.compared;
    if (!sameValue(a, b, options_.tolerance)) difference(what + ": " + change(a, b));
  }

  void statistics(const std::string& algorithm, const Json& a, const Json& b) {
    for (const std::string& name : unionOfKeys(a, b)) {
      const std::string what = algorithm + " " + name;
      if (!a.contains(name) || !b.contains(name)) {
        only(what, a.contains(name));
        continue;
      }
      statistic(what + " (" + a[name].value("unit", std::string()) + ")", a[name], b[name]);
    }
  }

  // Frame by frame, over the frames both ran; then the total.
  void statistic(const std::string& what, const Json& a, const Json& b) {
    std::vector<std::string> frames;
    std::uint64_t differing = 0;
    for (const auto& [i, j] : common_) {
      ++result_.compared;
      const Json& x = a["per_frame"][i];
      const Json& y = b["per_frame"][j];
      if (sameValue(x, y, options_.tolerance)) continue;
      ++differing;
      if (frames.size() < options_.frames_shown) {
        frames.push_back("frame " + frames_[i].dump() + " " + change(x, y));
      }
    }
    ++result_.compared;
    const bool totals_equal = sameValue(a["total"], b["total"], options_.tolerance);
    if (differing == 0 && totals_equal) return;
    std::string line = what + ":";
    for (std::size_t k = 0; k < frames.size(); ++k) line += (k ? ", " : " ") + frames[k];
    if (differing > frames.size()) {
      line += " and " + std::to_string(differing - frames.size()) + " more frames";
    }
    line += std::string(frames.empty() ? " " : "; ") + "total " + change(a["total"], b["total"]);
    result_.differing += differing + (totals_equal ? 0 : 1);
    result_.text += prefix_ + line + "\n";
  }

  std::string prefix_;
  const DiffOptions& options_;
  DiffResult& result_;
  Json frames_;                                              // A's frame indices
  std::vector<std::pair<std::size_t, std::size_t>> common_;  // positions in A and B
};

// A run's config.json as "key": value pairs, without the stamp of the hsvsim that wrote it.
std::map<std::string, nlohmann::json> configurationValues(const fs::path& file) {
  std::map<std::string, nlohmann::json> values;
  const nlohmann::json flat = config::loadJsonFile(file.string()).flatten();
  for (const auto& [pointer, v] : flat.items()) {
    std::string key = pointer.substr(1);
    std::replace(key.begin(), key.end(), '/', '.');
    if (key.rfind(std::string(config::kBuildStampKey) + ".", 0) != 0) values[key] = v;
  }
  return values;
}

// The two runs' configurations, key by key, when both wrote one (`run` does, `golden` not).
void diffConfigurations(const fs::path& a, const fs::path& b, DiffResult& result) {
  if (!fs::is_regular_file(a / "config.json") || !fs::is_regular_file(b / "config.json")) return;
  const auto x = configurationValues(a / "config.json");
  const auto y = configurationValues(b / "config.json");
  std::map<std::string, std::pair<nlohmann::json, nlohmann::json>> both;
  for (const auto& [k, v] : x) both[k].first = v;
  for (const auto& [k, v] : y) both[k].second = v;
  for (const auto& [key, values] : both) {
    ++result.compared;
    if (values.first == values.second) continue;
    ++result.differing;
    result.text +=
        "configuration " + key + ": " + shown(values.first) + " -> " + shown(values.second) + "\n";
  }
}

bool holds(const fs::path& dir, const char* file) {
  std::error_code error;
  return fs::exists(fs::symlink_status(dir / file, error));
}

// "point 3 (scene=knights, cache.psv.size_bytes=1024)"
std::string pointLabel(const IndexedPoint& p) {
  std::string axes;
  for (const auto& [key, v] : p.axes.items()) {
    axes +=
        (axes.empty() ? "" : ", ") + key + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  return "point " + std::to_string(p.index) + (axes.empty() ? "" : " (" + axes + ")");
}

PointRecord checkedRecord(const fs::path& dir, const IndexedPoint& p) {
  PointRecord r = readPointRecord(dir, p);
  if (r.state == PointState::Damaged) throw SweepStateError(r.error);
  return r;
}

void diffPoints(const fs::path& a, const IndexedPoint& pa, const fs::path& b,
                const IndexedPoint& pb, const DiffOptions& options, DiffResult& result) {
  const std::string label = pointLabel(pa);
  const PointRecord ra = checkedRecord(a, pa), rb = checkedRecord(b, pb);
  ++result.compared;
  if (ra.state != rb.state) {
    ++result.differing;
    result.text +=
        label + ": " + pointStateName(ra.state) + " -> " + pointStateName(rb.state) + "\n";
    return;
  }
  if (ra.state != PointState::Done) return;
  diffStats(readPointStats(a, pa), readPointStats(b, pb), label, options, result);
}

DiffResult diffSweeps(const fs::path& a, const fs::path& b, const DiffOptions& options) {
  const SweepIndex ia = readSweepIndex(a / "sweep.json"), ib = readSweepIndex(b / "sweep.json");
  std::map<std::string, const IndexedPoint*> in_b;
  for (const IndexedPoint& p : ib.points) in_b[p.id] = &p;
  DiffResult result;
  for (const IndexedPoint& pa : ia.points) {
    const auto pb = in_b.find(pa.id);
    if (pb == in_b.end()) {
      onlyOneHas(pointLabel(pa), true, result);
      continue;
    }
    diffPoints(a, pa, b, *pb->second, options, result);
    in_b.erase(pb);
  }
  for (const IndexedPoint& pb : ib.points) {
    if (in_b.count(pb.id) != 0) onlyOneHas(pointLabel(pb), false, result);
  }
  return result;
}

}  // namespace

void diffStats(const Json& a, const Json& b, const std::string& label, const DiffOptions& options,
               DiffResult& result) {
  StatsDiff diff(label, options, result);
  diff.inputs(a, b);
  diff.algorithms(a, b);
}

DiffResult diffResults(const fs::path& a, const fs::path& b, const DiffOptions& options) {
  const auto kind = [](const fs::path& dir) -> std::string {
    if (holds(dir, "sweep.json")) return "sweep";
    if (holds(dir, "stats.json")) return "run";
    throw config::InputError(dir.string() +
                             ": neither a run directory (stats.json) nor a sweep directory "
                             "(sweep.json)");
  };
  const std::string ka = kind(a), kb = kind(b);
  if (ka != kb) {
    throw config::InputError(a.string() + " is a " + ka + " directory and " + b.string() + " a " +
                             kb + " directory: compare two of a kind");
  }
  if (ka == "sweep") return diffSweeps(a, b, options);
  DiffResult result;
  diffConfigurations(a, b, result);
  diffStats(readStatsFile(a / "stats.json"), readStatsFile(b / "stats.json"), "", options, result);
  return result;
}

}  // namespace hsvsim::sweep
