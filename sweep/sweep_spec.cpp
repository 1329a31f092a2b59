#include "sweep/sweep_spec.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "config/config_error.h"
#include "config/dotted_key.h"
#include "config/json_document.h"
#include "config/printable_text.h"

namespace hsvsim::sweep {

using testbench::readFrameRange;
using testbench::readResolution;
namespace {

using Json = nlohmann::json;

// One dimension of the product: several keys whose values change together.
struct Dimension {
  std::vector<std::string> keys;
  std::vector<std::vector<Json>> values;  // values[i][k]: the i-th step of keys[k]
};

class SpecReader {
 public:
  SpecReader(std::string path, ConfigKeyCheck check)
      : path_(std::move(path)),
        directory_(std::filesystem::path(path_).parent_path()),
        check_(std::move(check)) {}

  // Control characters of the spec's own strings are shown, so a NUL cannot cut the message.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SweepSpecError(path_ + ": " + config::printableText(key + ": " + what));
  }

  void checkKeys(const Json& j, const std::string& key,
                 std::initializer_list<const char*> known) const {
    if (!j.is_object()) fail(key, "expected an object");
    for (const auto& [name, value] : j.items()) {
      bool ok = false;
      for (const char* k : known) ok = ok || name == k;
      if (!ok) fail(key.empty() ? name : key + "." + name, "unknown key");
    }
  }

  std::string string(const Json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string");
    return j.get<std::string>();
  }

  // A name of a file or scene: a string that a path can hold.
  std::string name(const Json& j, const std::string& key) const {
    std::string text = string(j, key);
    if (text.empty()) fail(key, "expected a name, not an empty string");
    if (config::printableText(text) != text) fail(key, "holds a control character");
    return text;
  }

  // A file named relative to the spec, or the name as given when no such file exists
  // (a built-in scene).
  std::string relative(const std::string& name) const {
    const std::filesystem::path p = directory_ / name;
    std::error_code error;  // a name too long for a path is not there
    return std::filesystem::path(name).is_relative() && std::filesystem::exists(p, error)
               ? p.string()
               : name;
  }

  // A scene entry: a name or file, or {"scene", "frames", "resolution"}; as the scene's name
  // as written, its frames, its resolution, and the file it names. The name as written is
  // the axis value, so that a point's identity does not depend on how the spec was named
  // (its points run with the spec's absolute path).
  std::vector<Json> scene(const Json& j, const std::string& key) const {
    Json entry = j.is_string() ? Json{{"scene", j}} : j;
    checkKeys(entry, key, {"scene", "frames", "resolution"});
    if (!entry.contains("scene")) fail(key, "needs scene");
    for (const char* axis : {"frames", "resolution"}) {
      if (entry.contains(axis)) checkAxisValue(axis, entry[axis], key + "." + axis);
    }
    const std::string scene = name(entry["scene"], key + ".scene");
    return {Json(scene), entry.value("frames", Json()), entry.value("resolution", Json()),
            Json(relative(scene))};
  }

  // Values of the axes that are not configuration keys, checked as the spec gives them.
  void checkAxisValue(const std::string& axis, const Json& v, const std::string& key) const {
    if (axis == "frames" && !(v.is_string() && readFrameRange(v.get<std::string>()))) {
      fail(key, "expected frames as \"A..B\"");
    }
    if (axis == "resolution" && !(v.is_string() && readResolution(v.get<std::string>()))) {
      fail(key, "expected a resolution as \"WxH\", each in 1..16384");
    }
    if (axis == "algorithm" && !(v.is_string() && golden::parseAlgorithm(v.get<std::string>()))) {
      fail(key, "expected one of bf, db, h, hdb");
    }
    if (axis == "volume_order" &&
        !(v.is_string() && stimuli::parseVolumeOrder(v.get<std::string>()))) {
      fail(key, std::string("expected ") + stimuli::kVolumeOrderNames);
    }
    if (axis == "triangle_order" &&
        !(v.is_string() && stimuli::parseTriangleOrder(v.get<std::string>()))) {
      fail(key, std::string("expected ") + stimuli::kTriangleOrderNames);
    }
  }

  // A configuration key's value: a number, string or boolean.
  void checkScalar(const Json& v, const std::string& key) const {
    if (v.is_object() || v.is_array() || v.is_null()) {
      fail(key, "expected a number, string or boolean");
    }
  }

  // {"key", "values"}: one key's steps.
  Dimension axis(const Json& j, const std::string& key) const {
    checkKeys(j, key, {"key", "values"});
    if (!j.contains("key") || !j.contains("values")) fail(key, "needs key and values");
    const std::string name = string(j["key"], key + ".key");
    if (name == "scene") fail(key + ".key", "scenes are the spec's scenes list");
    const bool config_key = !isInputAxis(name);
    if (config_key) checkConfigKey(name, key + ".key");
    const Json& values = j["values"];
    if (!values.is_array() || values.empty()) fail(key + ".values", "expected a non-empty array");
    Dimension d;
    d.keys.push_back(name);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Json& v = values[i];
      const std::string where = key + ".values[" + std::to_string(i) + "]";
      checkScalar(v, where);
      checkAxisValue(name, v, where);
      if (config_key) checkValue(name, v, where);
      d.values.push_back({v});
    }
    return d;
  }

  // A key as messages show it: a key too long to be one is cut.
  static std::string shown(const std::string& name) {
    constexpr std::size_t kShown = 48;
    if (name.size() <= 2 * kShown) return name;
    return name.substr(0, kShown) + "... (" + std::to_string(name.size()) + " bytes)";
  }

  // The shape --set asks of a key, checked by the one writer both use.
  void checkConfigKey(const std::string& name, const std::string& key) const {
    Json scratch = Json::object();
    try {
      config::writeDottedKey(scratch, name, Json());
    } catch (const config::ConfigError& e) {
      fail(key, shown(name) + " is not a configuration key: " + e.what());
    }
  }

  // The key's value as --set's would be checked, when the reader was given the check.
  void checkValue(const std::string& name, const Json& value, const std::string& key) const {
    if (!check_) return;
    try {
      check_(name, value);
    } catch (const config::ConfigError& e) {
      fail(key, e.what());
    }
  }

  // Writes a configuration key of the spec into a point's document.
  void writeKey(Json& document, const std::string& name, const Json& value,
                const std::string& key) const {
    try {
      config::writeDottedKey(document, name, value);
    } catch (const config::ConfigError& e) {
      fail(key, shown(name) + ": " + e.what());
    }
  }

  // {"zip": [axis, axis, ...]}: keys stepping together, with equally many values.
  Dimension zip(const Json& j, const std::string& key) const {
    checkKeys(j, key, {"zip"});
    const Json& parts = j["zip"];
    if (!parts.is_array() || parts.empty()) fail(key + ".zip", "expected a non-empty array");
    Dimension d;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const std::string part_key = key + ".zip[" + std::to_string(p) + "]";
      const Dimension one = axis(parts[p], part_key);
      if (p > 0 && one.values.size() != d.values.size()) {
        fail(part_key + ".values", "has " + std::to_string(one.values.size()) +
                                       " values where the zip's first key has " +
                                       std::to_string(d.values.size()));
      }
      d.keys.push_back(one.keys[0]);
      d.values.resize(one.values.size());
      for (std::size_t i = 0; i < one.values.size(); ++i) d.values[i].push_back(one.values[i][0]);
    }
    return d;
  }

  Json baseConfig(const Json& spec) const {
    Json document = Json::object();
    if (spec.contains("config")) {
      const std::string file = relative(name(spec["config"], "config"));
      try {
        document = config::loadJsonFile(file);
      } catch (const config::InputError& e) {
        fail("config", e.what());
      }
      if (!document.is_object()) fail("config", file + ": expected a JSON object");
    }
    if (spec.contains("set")) {
      if (!spec["set"].is_object()) fail("set", "expected an object of key: value");
      for (const auto& [k, v] : spec["set"].items()) {
        checkConfigKey(k, "set");
        const std::string where = "set." + k;
        checkScalar(v, where);
        checkValue(k, v, where);
        writeKey(document, k, v, where);
      }
    }
    return document;
  }

  // The keys that are not configuration keys: they choose the point's input or algorithm.
  static bool isInputAxis(const std::string& name) {
    for (const char* k : {"frames", "resolution", "algorithm", "volume_order", "triangle_order"}) {
      if (name == k) return true;
    }
    return false;
  }

 private:
  std::string path_;
  std::filesystem::path directory_;
  ConfigKeyCheck check_;
};

std::vector<golden::Algorithm> algorithmsOf(const SpecReader& r, const Json& spec) {
  if (!spec.contains("algorithms")) {
    return {golden::kAllAlgorithms.begin(), golden::kAllAlgorithms.end()};
  }
  const Json& list = spec["algorithms"];
  if (!list.is_array() || list.empty()) r.fail("algorithms", "expected a non-empty array");
  std::vector<golden::Algorithm> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "algorithms[" + std::to_string(i) + "]";
    r.checkAxisValue("algorithm", list[i], key);
    const golden::Algorithm a = *golden::parseAlgorithm(list[i].get<std::string>());
    if (std::find(out.begin(), out.end(), a) != out.end()) r.fail(key, "named twice");
    out.push_back(a);
  }
  return out;
}

// Applies the value of one key to a point under construction.
void applyValue(const SpecReader& r, SweepPoint& p, const std::string& key, const Json& v) {
  if (key == "frames") {
    p.input.has_frames = true;
    p.input.frames = *readFrameRange(v.get<std::string>());
  } else if (key == "resolution") {
    const auto wh = *readResolution(v.get<std::string>());
    p.input.width = wh.first;
    p.input.height = wh.second;
  } else if (key == "algorithm") {
    p.algorithms = {*golden::parseAlgorithm(v.get<std::string>())};
  } else if (key == "volume_order") {
    p.input.volume_order = stimuli::parseVolumeOrder(v.get<std::string>());
  } else if (key == "triangle_order") {
    p.input.triangle_order = stimuli::parseTriangleOrder(v.get<std::string>());
  } else {
    r.writeKey(p.config_document, key, v, "axes");
  }
}

// A scene entry (scene, frames, resolution): the scene is the first axis; its frames and
// resolution, when given, are the entry's own, not axes.
void applySceneEntry(const SpecReader& r, SweepPoint& p, const std::vector<Json>& entry) {
  p.input.scene = entry[3].get<std::string>();
  p.axis_values.emplace_back("scene", entry[0]);
  if (!entry[1].is_null()) applyValue(r, p, "frames", entry[1]);
  if (!entry[2].is_null()) applyValue(r, p, "resolution", entry[2]);
}

// The product's size, refused past kMaxSweepPoints before any multiplication can wrap.
std::size_t pointCount(const SpecReader& r, const std::vector<Dimension>& dims) {
  std::size_t total = 1;
  std::string sizes;
  for (const Dimension& d : dims)
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(d.values.size());
  for (const Dimension& d : dims) {
    if (d.values.size() > kMaxSweepPoints / total) {
      r.fail("axes",
             "expand to more than " + std::to_string(kMaxSweepPoints) + " points (" + sizes + ")");
    }
    total *= d.values.size();
  }
  return total;
}

// Point n of the product, last axis fastest.
SweepPoint expandPoint(const SpecReader& r, const SweepPoint& base,
                       const std::vector<Dimension>& dims, std::size_t total, std::size_t n) {
  SweepPoint p = base;
  p.index = n;
  std::size_t rest = n, stride = total;
  for (const Dimension& d : dims) {
    stride /= d.values.size();
    const std::vector<Json>& step = d.values[rest / stride];
    rest %= stride;
    if (&d == &dims[0]) {
      applySceneEntry(r, p, step);
      continue;
    }
    for (std::size_t k = 0; k < d.keys.size(); ++k) {
      p.axis_values.emplace_back(d.keys[k], step[k]);
      applyValue(r, p, d.keys[k], step[k]);
    }
  }
  return p;
}

// Reads the spec and expands every point, or only `only` when given.
SweepSpec readSpec(const std::string& path, std::optional<std::size_t> only,
                   const ConfigKeyCheck& check) {
  Json spec;
  try {
    spec = config::loadJsonFile(path);
  } catch (const config::InputError& e) {
    throw SweepSpecError(e.what());
  }
  const SpecReader r(path, check);
  r.checkKeys(spec, "", {"config", "set", "scenes", "algorithms", "axes", "bottleneck"});
  SweepPoint base;
  base.config_document = r.baseConfig(spec);
  base.algorithms = algorithmsOf(r, spec);
  if (spec.contains("bottleneck")) {
    if (!spec["bottleneck"].is_boolean()) r.fail("bottleneck", "expected true or false");
    base.bottleneck = spec["bottleneck"].get<bool>();
  }

  // The scene list is the first dimension; every axis multiplies it.
  if (!spec.contains("scenes") || !spec["scenes"].is_array() || spec["scenes"].empty()) {
    r.fail("scenes", "expected a non-empty array of scenes");
  }
  std::vector<Dimension> dims(1);
  dims[0].keys = {"scene", "frames", "resolution"};
  for (std::size_t i = 0; i < spec["scenes"].size(); ++i) {
    dims[0].values.push_back(r.scene(spec["scenes"][i], "scenes[" + std::to_string(i) + "]"));
  }
  if (spec.contains("axes")) {
    const Json& axes = spec["axes"];
    if (!axes.is_array()) r.fail("axes", "expected an array");
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const std::string key = "axes[" + std::to_string(i) + "]";
      dims.push_back(axes[i].contains("zip") ? r.zip(axes[i], key) : r.axis(axes[i], key));
    }
  }
  SweepSpec out;
  out.path = path;
  out.axis_keys = {"scene"};
  for (std::size_t d = 1; d < dims.size(); ++d) {
    for (const std::string& k : dims[d].keys) {
      if (std::find(out.axis_keys.begin(), out.axis_keys.end(), k) != out.axis_keys.end()) {
        r.fail("axes", "key " + k + " is an axis twice");
      }
      out.axis_keys.push_back(k);
    }
  }
  if (spec.contains("algorithms") &&
      std::find(out.axis_keys.begin(), out.axis_keys.end(), "algorithm") != out.axis_keys.end()) {
    r.fail("algorithms", "excludes an algorithm axis");
  }
  out.point_count = pointCount(r, dims);
  if (only) {
    if (*only >= out.point_count) {
      throw SweepSpecError(path + ": has " + std::to_string(out.point_count) +
                           " points, no point " + std::to_string(*only));
    }
    out.points.push_back(expandPoint(r, base, dims, out.point_count, *only));
    return out;
  }
  out.points.reserve(out.point_count);
  for (std::size_t n = 0; n < out.point_count; ++n) {
    out.points.push_back(expandPoint(r, base, dims, out.point_count, n));
  }
  return out;
}

}  // namespace

SweepSpec loadSweepSpec(const std::string& path, const ConfigKeyCheck& check) {
  return readSpec(path, std::nullopt, check);
}

SweepSpec loadSweepPoint(const std::string& path, std::size_t index, const ConfigKeyCheck& check) {
  return readSpec(path, index, check);
}

nlohmann::json SweepPoint::axes() const {
  nlohmann::json axes = nlohmann::json::object();
  for (const auto& [k, v] : axis_values) axes[k] = v;
  return axes;
}

}  // namespace hsvsim::sweep
