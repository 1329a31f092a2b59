#include "sweep/sweep_state.h"

#include <cmath>

#include "config/input_file.h"
#include "config/json_document.h"
#include "config/printable_text.h"
#include "golden/counters.h"
#include "stimuli/output_file.h"
#include "sweep/content_hash.h"
#include "tlm/traffic_class.h"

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

  const Json& member(const Json& object, const std::string& field, const char* name) const {
    const auto it = object.find(name);
    if (it == object.end()) fail(field.empty() ? name : field + "." + name, "missing");
    return *it;
  }
  const Json& object(const Json& j, const std::string& field) const {
    if (!j.is_object()) fail(field, "expected an object");
    return j;
  }
  const Json& array(const Json& j, const std::string& field) const {
    if (!j.is_array()) fail(field, "expected an array");
    return j;
  }
  std::string string(const Json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.get<std::string>();
  }
  bool boolean(const Json& j, const std::string& field) const {
    if (!j.is_boolean()) fail(field, "expected true or false");
    return j.get<bool>();
  }
  std::uint64_t count(const Json& j, const std::string& field,
                      std::uint64_t max = kMaxCount) const {
    if (!j.is_number_unsigned() || j.get<std::uint64_t>() > max) {
      fail(field, "expected an integer in 0.." + std::to_string(max));
    }
    return j.get<std::uint64_t>();
  }
  double duration(const Json& j, const std::string& field) const {
    if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < 0 ||
        j.get<double>() > 1e18) {
      fail(field, "expected a finite number in 0..1e18");
    }
    return j.get<double>();
  }

 private:
  std::string file_;
};

// A state file checked as every JSON input is; `keep`, when given, drops parts of the
// document as they are parsed (nlohmann's parser callback).
Json readStateJson(const fs::path& file, std::uint64_t max_bytes,
                   const Json::parser_callback_t& keep = nullptr) {
  std::string text;
  try {
    text = config::readInputFile(file.string(), max_bytes);
    config::checkJsonDocument(text, file.string());
  } catch (const config::InputError& e) {
    throw SweepStateError(e.what());
  }
  return Json::parse(text, keep);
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

const char* stateName(PointState s) {
  return s == PointState::Done ? "done" : "failed";
}

void checkFrame(const Fields& f, const Json& frame, const std::string& at,
                const std::vector<std::string>& counters) {
  f.object(frame, at);
  const Json& times = f.object(f.member(frame, at, "simulated_ns"), at + ".simulated_ns");
  for (const char* phase : {"prepass", "shadow", "lighting"}) {
    f.duration(f.member(times, at + ".simulated_ns", phase), at + ".simulated_ns." + phase);
  }
  f.count(f.member(frame, at, "volumes_overflowed"), at + ".volumes_overflowed");
  const Json& dram = f.object(f.member(frame, at, "dram_bytes"), at + ".dram_bytes");
  for (std::size_t c = 0; c < mem::kTrafficClassCount; ++c) {
    const std::string cls(mem::trafficClassName(static_cast<mem::TrafficClass>(c)));
    const std::string where = at + ".dram_bytes." + cls;
    const Json& bytes = f.object(f.member(dram, at + ".dram_bytes", cls.c_str()), where);
    f.count(f.member(bytes, where, "read"), where + ".read");
    f.count(f.member(bytes, where, "written"), where + ".written");
  }
  const Json& values = f.object(f.member(frame, at, "counters"), at + ".counters");
  for (const std::string& name : counters) {
    f.count(f.member(values, at + ".counters", name.c_str()), at + ".counters." + name);
  }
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
    r.seconds = f.duration(f.member(j, "", "seconds"), "seconds");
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
  Json j{{"index", point.index},     {"id", point.id},   {"status", stateName(r.state)},
         {"exit_code", r.exit_code}, {"error", r.error}, {"seconds", r.seconds}};
  if (r.state == PointState::Done) {
    const auto stats = fingerprint(out / "stats.json");
    if (!stats) throw std::runtime_error((out / "stats.json").string() + ": cannot be read back");
    j["stats_bytes"] = stats->first;
    j["stats_sha256"] = stats->second;
  }
  stimuli::writeFileAtomically((out / "point.json").string(), j.dump(2) + "\n");
}

Json readPointStats(const fs::path& dir, const IndexedPoint& point) {
  const fs::path file = pointDirectory(dir, point.id) / "stats.json";
  Json j = readStateJson(file, kMaxStateFileBytes);
  const Fields f(file.string());
  f.object(j, "stats.json");
  const Json& algorithms = f.object(f.member(j, "", "algorithms"), "algorithms");
  const std::vector<std::string> counters = golden::counterNames();
  for (const auto& [name, a] : algorithms.items()) {
    const std::string at = "algorithms." + name;
    f.object(a, at);
    f.boolean(f.member(a, at, "bit_exact"), at + ".bit_exact");
    f.string(f.member(a, at, "bound_by"), at + ".bound_by");
    const Json& frames = f.array(f.member(a, at, "frames"), at + ".frames");
    for (std::size_t i = 0; i < frames.size(); ++i) {
      checkFrame(f, frames[i], at + ".frames[" + std::to_string(i) + "]", counters);
    }
  }
  // The unit statistics results.csv reads (sweep_results.cpp), where the run has them.
  const Json& modules = f.object(f.member(j, "", "modules"), "modules");
  for (const auto& [name, a] : algorithms.items()) {
    for (const auto& [module, stat] :
         {std::pair{".stage1", "stalled_time"}, std::pair{".psv_pool", "stalls"}}) {
      const std::string at = "modules." + name + module;
      const auto m = modules.find(name + module);
      if (m == modules.end()) continue;
      f.object(*m, at);
      const auto s = m->find(stat);
      if (s == m->end()) continue;
      f.duration(f.member(f.object(*s, at + "." + stat), at + "." + stat, "value"),
                 at + "." + stat + ".value");
    }
  }
  return j;
}

std::optional<Json> readOptionalStateFile(const fs::path& file) {
  try {
    return readStateJson(file, kMaxMarkerFileBytes);
  } catch (const SweepStateError&) {
    return std::nullopt;
  }
}

}  // namespace hsvsim::sweep
