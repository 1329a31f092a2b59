#include "sweep/sweep_state.h"

#include <cmath>
#include <sstream>

#include "config/build_info.h"
#include "config/input_file.h"
#include "config/json_document.h"
#include "config/printable_text.h"
#include "config/timing_mode.h"
#include "stimuli/output_file.h"
#include "sweep/content_hash.h"

namespace hsvsim::sweep {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// Counters and byte counts above this lose their exact value in a double (results.csv's
// readers hold them so); no frame comes near.
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 53;

// Reads the fields of one state file, each checked; errors name the file and the field.
class Fields {
 public:
  explicit Fields(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw SweepStateError(file_ + ": " + config::printableText(field + ": " + what));
  }

  // Each reader takes either kind of document: nlohmann::json, or ordered_json where the
  // order of the members matters (stats.json's statistics are results.csv's columns).
  template <typename J>
  const J& member(const J& object, const std::string& field, const char* name) const {
    const auto it = object.find(name);
    if (it == object.end()) fail(field.empty() ? name : field + "." + name, "missing");
    return *it;
  }
  template <typename J>
  const J& object(const J& j, const std::string& field) const {
    if (!j.is_object()) fail(field, "expected an object");
    return j;
  }
  template <typename J>
  const J& array(const J& j, const std::string& field) const {
    if (!j.is_array()) fail(field, "expected an array");
    return j;
  }
  template <typename J>
  std::string string(const J& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.template get<std::string>();
  }
  template <typename J>
  bool boolean(const J& j, const std::string& field) const {
    if (!j.is_boolean()) fail(field, "expected true or false");
    return j.template get<bool>();
  }
  template <typename J>
  std::uint64_t count(const J& j, const std::string& field, std::uint64_t max = kMaxCount) const {
    if (!j.is_number_unsigned() || j.template get<std::uint64_t>() > max) {
      fail(field, "expected an integer in 0.." + std::to_string(max));
    }
    return j.template get<std::uint64_t>();
  }
  template <typename J>
  double amount(const J& j, const std::string& field) const {
    if (!j.is_number() || !std::isfinite(j.template get<double>()) ||
        j.template get<double>() < 0 || j.template get<double>() > 1e18) {
      fail(field, "expected a finite number in 0..1e18");
    }
    return j.template get<double>();
  }

 private:
  std::string file_;
};

// A state file checked as every JSON input is; `keep`, when given, drops parts of the
// document as they are parsed (nlohmann's parser callback).
template <typename J = Json>
J readStateJson(const fs::path& file, std::uint64_t max_bytes,
                const typename J::parser_callback_t& keep = nullptr) {
  std::string text;
  try {
    text = config::readInputFile(file.string(), max_bytes);
    config::checkJsonDocument(text, file.string());
  } catch (const config::InputError& e) {
    throw SweepStateError(e.what());
  }
  return J::parse(text, keep);
}

IndexedPoint readIndexedPoint(const Fields& f, const Json& j, std::size_t position,
                              const std::vector<std::string>& axis_keys) {
  const std::string at = "points[" + std::to_string(position) + "]";
  f.object(j, at);
  IndexedPoint p;
  p.index = f.count(f.member(j, at, "index"), at + ".index", position);
  if (p.index != position) f.fail(at + ".index", "expected " + std::to_string(position));
  p.id = f.string(f.member(j, at, "id"), at + ".id");
  if (!isPointId(p.id)) f.fail(at + ".id", "expected 16 hexadecimal digits");
  p.axes = f.object(f.member(j, at, "axes"), at + ".axes");
  for (const std::string& k : axis_keys) {
    const Json& v = f.member(p.axes, at + ".axes", k.c_str());
    if (v.is_object() || v.is_array() || v.is_null()) {
      f.fail(at + ".axes." + k, "expected a number, string or boolean");
    }
  }
  for (const auto& [field, target] :
       {std::pair{"frames", &p.frames}, {"resolution", &p.resolution}}) {
    const Json& v = f.member(j, at, field);
    if (!v.is_null()) *target = f.string(v, at + "." + field);
  }
  p.first_frame = f.count(f.member(j, at, "first_frame"), at + ".first_frame", 100000);
  const Json& algorithms = f.array(f.member(j, at, "algorithms"), at + ".algorithms");
  if (algorithms.empty()) f.fail(at + ".algorithms", "expected at least one algorithm");
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    p.algorithms.push_back(f.string(algorithms[a], at + ".algorithms[" + std::to_string(a) + "]"));
  }
  return p;
}

// The size and SHA-256 of a file as a marker records them; nullopt when it is not a readable
// regular file within the limit.
std::optional<std::pair<std::uint64_t, std::string>> fingerprint(const fs::path& file) {
  try {
    const std::string bytes = config::readInputFile(file.string(), kMaxStateFileBytes);
    return std::pair{static_cast<std::uint64_t>(bytes.size()), contentHash(bytes)};
  } catch (const config::InputError&) {
    return std::nullopt;
  }
}

// A statistic's name is a column of results.csv: lower-case letters, digits, '_' and '.'.
bool isStatisticName(const std::string& name) {
  return !name.empty() && name.size() <= 128 &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_.") == std::string::npos;
}

// One statistic of an algorithm: unit, description, a value per frame and a total, each a
// finite number in 0..1e18; returns its frame count.
std::size_t checkStatistic(const Fields& f, const nlohmann::ordered_json& s,
                           const std::string& at) {
  f.object(s, at);
  f.string(f.member(s, at, "unit"), at + ".unit");
  f.string(f.member(s, at, "description"), at + ".description");
  const auto& per_frame = f.array(f.member(s, at, "per_frame"), at + ".per_frame");
  for (std::size_t i = 0; i < per_frame.size(); ++i) {
    f.amount(per_frame[i], at + ".per_frame[" + std::to_string(i) + "]");
  }
  f.amount(f.member(s, at, "total"), at + ".total");
  return per_frame.size();
}

}  // namespace

bool isPointId(const std::string& id) {
  return id.size() == 16 && id.find_first_not_of("0123456789abcdef") == std::string::npos;
}

fs::path pointDirectory(const fs::path& dir, const std::string& id) {
  return dir / "points" / id;
}

Json sweepIndexJson(const SweepIndex& index) {
  Json points = Json::array();
  for (const IndexedPoint& p : index.points) {
    points.push_back({{"index", p.index},
                      {"id", p.id},
                      {"axes", p.axes},
                      {"frames", p.frames.empty() ? Json() : Json(p.frames)},
                      {"first_frame", p.first_frame},
                      {"resolution", p.resolution.empty() ? Json() : Json(p.resolution)},
                      {"algorithms", p.algorithms}});
  }
  return {{"spec", index.spec}, {"axis_keys", index.axis_keys}, {"points", points}};
}

SweepIndex readSweepIndex(const fs::path& file, std::optional<std::size_t> only) {
  // With `only`, every point but that one is dropped once parsed; the objects at depth 2 are
  // the points' (the other top-level members hold strings).
  std::size_t count = 0;
  const Json j = readStateJson(
      file, kMaxStateFileBytes,
      only ? Json::parser_callback_t([&](int depth, Json::parse_event_t event, Json&) {
        return depth != 2 || event != Json::parse_event_t::object_end || count++ == *only;
      })
           : nullptr);
  const Fields f(file.string());
  f.object(j, "sweep.json");
  SweepIndex index;
  index.spec = f.string(f.member(j, "", "spec"), "spec");
  const Json& keys = f.array(f.member(j, "", "axis_keys"), "axis_keys");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    index.axis_keys.push_back(f.string(keys[k], "axis_keys[" + std::to_string(k) + "]"));
  }
  const Json& points = f.array(f.member(j, "", "points"), "points");
  if (only) {
    index.point_count = count;
    if (*only >= count) {
      f.fail("points",
             "has " + std::to_string(count) + " points, no point " + std::to_string(*only));
    }
    if (points.size() != 1) f.fail("points", "expected an array of points");
    index.points.push_back(readIndexedPoint(f, points[0], *only, index.axis_keys));
    return index;
  }
  if (points.empty()) f.fail("points", "expected at least one point");
  index.point_count = points.size();
  index.points.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    index.points.push_back(readIndexedPoint(f, points[i], i, index.axis_keys));
  }
  return index;
}

const char* pointStateName(PointState s) {
  switch (s) {
    case PointState::Done:
      return "done";
    case PointState::Failed:
      return "failed";
    case PointState::Damaged:
      return "damaged";
    default:
      return "not run";
  }
}

PointRecord readPointRecord(const fs::path& dir, const IndexedPoint& point) {
  const fs::path file = pointDirectory(dir, point.id) / "point.json";
  std::error_code error;
  if (!fs::exists(fs::symlink_status(file, error))) return {};
  PointRecord r;
  try {
    const Json j = readStateJson(file, kMaxMarkerFileBytes);
    const Fields f(file.string());
    f.object(j, "point.json");
    if (f.string(f.member(j, "", "id"), "id") != point.id) f.fail("id", "not this point's");
    const std::string status = f.string(f.member(j, "", "status"), "status");
    if (status != "done" && status != "failed") f.fail("status", "expected done or failed");
    const Json& code = f.member(j, "", "exit_code");
    if (!code.is_number_integer() || code.get<std::int64_t>() < -1 ||
        code.get<std::int64_t>() > 255) {
      f.fail("exit_code", "expected an integer in -1..255");
    }
    r.exit_code = code.get<int>();
    r.error = f.string(f.member(j, "", "error"), "error");
    r.seconds = f.amount(f.member(j, "", "seconds"), "seconds");
    if (const auto stamp = j.find(config::kBuildStampKey); stamp != j.end()) {
      const std::string at = config::kBuildStampKey;
      f.object(*stamp, at);
      r.version = f.string(f.member(*stamp, at, "version"), at + ".version");
      r.commit = f.string(f.member(*stamp, at, "commit"), at + ".commit");
    }
    if (status == "failed") {
      r.state = PointState::Failed;
      return r;
    }
    const std::uint64_t size = f.count(f.member(j, "", "stats_bytes"), "stats_bytes");
    const std::string sha = f.string(f.member(j, "", "stats_sha256"), "stats_sha256");
    const fs::path stats = pointDirectory(dir, point.id) / "stats.json";
    const auto now = fingerprint(stats);
    if (!now) {
      f.fail("stats_sha256", stats.string() + " is missing or not a readable regular file");
    }
    if (now->first != size || now->second != sha) {
      f.fail("stats_sha256", stats.string() + " is not the file the point wrote (" +
                                 std::to_string(now->first) + " bytes, recorded " +
                                 std::to_string(size) + ")");
    }
    r.state = PointState::Done;
  } catch (const SweepStateError& e) {
    r.state = PointState::Damaged;
    r.error = e.what();
  }
  return r;
}

void writePointRecord(const fs::path& dir, const IndexedPoint& point, const PointRecord& r) {
  const fs::path out = pointDirectory(dir, point.id);
  Json j{{"index", point.index},     {"id", point.id},   {"status", pointStateName(r.state)},
         {"exit_code", r.exit_code}, {"error", r.error}, {"seconds", r.seconds}};
  j[config::kBuildStampKey] = config::buildStamp<Json>();
  if (r.state == PointState::Done) {
    const auto stats = fingerprint(out / "stats.json");
    if (!stats) throw std::runtime_error((out / "stats.json").string() + ": cannot be read back");
    j["stats_bytes"] = stats->first;
    j["stats_sha256"] = stats->second;
  }
  stimuli::writeFileAtomically((out / "point.json").string(), j.dump(2) + "\n");
}

nlohmann::ordered_json readStatsFile(const fs::path& file) {
  nlohmann::ordered_json j = readStateJson<nlohmann::ordered_json>(file, kMaxStateFileBytes);
  const Fields f(file.string());
  f.object(j, "stats.json");
  const std::string model = f.string(f.member(j, "", "model"), "model");
  if (model != "tlm" && model != "golden") f.fail("model", "expected tlm or golden");
  const bool tlm = model == "tlm";
  if (tlm) {
    const std::string timing = f.string(f.member(j, "", "timing"), "timing");
    if (!config::timingModeNamed(timing)) f.fail("timing", "expected lt or at");
  }
  const auto& frame_list = f.array(f.member(j, "", "frames"), "frames");
  for (const auto& frame : frame_list) {
    if (!frame.is_number_unsigned()) f.fail("frames", "expected frame indices");
  }
  const auto& algorithms = f.object(f.member(j, "", "algorithms"), "algorithms");
  for (const auto& [name, a] : algorithms.items()) {
    const std::string at = "algorithms." + name;
    f.object(a, at);
    if (tlm) {
      f.boolean(f.member(a, at, "bit_exact"), at + ".bit_exact");
      f.string(f.member(a, at, "bound_by"), at + ".bound_by");
    }
    const auto& statistics = f.object(f.member(a, at, "statistics"), at + ".statistics");
    std::optional<std::size_t> frames;
    for (const auto& [stat, s] : statistics.items()) {
      const std::string where = at + ".statistics." + stat;
      if (!isStatisticName(stat)) {
        f.fail(where, "a statistic's name is lower-case letters, digits, '_' and '.'");
      }
      const std::size_t n = checkStatistic(f, s, where);
      if (n != frame_list.size()) {
        f.fail(where + ".per_frame", std::to_string(n) + " frames where frames lists " +
                                         std::to_string(frame_list.size()));
      }
    }
  }
  return j;
}

nlohmann::ordered_json readPointStats(const fs::path& dir, const IndexedPoint& point) {
  const fs::path file = pointDirectory(dir, point.id) / "stats.json";
  nlohmann::ordered_json j = readStatsFile(file);
  if (j["model"] != "tlm") Fields(file.string()).fail("model", "expected tlm: a point's run");
  return j;
}

std::optional<Json> readOptionalStateFile(const fs::path& file) {
  try {
    return readStateJson(file, kMaxMarkerFileBytes);
  } catch (const SweepStateError&) {
    return std::nullopt;
  }
}

std::vector<double> frameTimesNs(const nlohmann::ordered_json& statistics) {
  std::vector<double> ns;
  for (const auto& [name, s] : statistics.items()) {
    if (name.rfind("simulated_time.", 0) != 0) continue;
    const auto& per_frame = s["per_frame"];
    ns.resize(per_frame.size(), 0.0);
    for (std::size_t f = 0; f < per_frame.size(); ++f) ns[f] += per_frame[f].get<double>();
  }
  return ns;
}

std::string runDirectoryError(const std::filesystem::path& dir) {
  const std::optional<Json> status = readOptionalStateFile(dir / "status.json");
  if (status && status->is_object() && status->contains("error") &&
      (*status)["error"].is_string()) {
    return (*status)["error"].get<std::string>();
  }
  std::string log;
  try {
    log = config::readInputFile((dir / "log.txt").string(), kMaxStateFileBytes);
  } catch (const config::InputError&) {
    return {};
  }
  std::istringstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("hsvsim: ", 0) == 0 && line.rfind("hsvsim: warning", 0) != 0)
      last = line.substr(8);
  }
  return last;
}

}  // namespace hsvsim::sweep
