#include "stimuli/scene_description.h"

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "config/json_document.h"

namespace hsvsim::stimuli {
namespace {

using Json = nlohmann::json;

class Parser {
 public:
  explicit Parser(std::string where) : where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SceneError(where_ + ": " + key + ": " + what);
  }

  void keys(const Json& j, const std::string& path,
            std::initializer_list<const char*> known) const {
    if (!j.is_object()) fail(path.empty() ? "scene" : path, "expected an object");
    for (const auto& [key, value] : j.items()) {
      bool ok = false;
      for (const char* k : known) ok = ok || key == k;
      if (!ok) fail(join(path, key), "unknown key");
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  double number(const Json& j, const std::string& key, double lo, double hi) const {
    if (!j.is_number()) fail(key, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }

  std::int64_t integer(const Json& j, const std::string& key, std::int64_t lo,
                       std::int64_t hi) const {
    if (!j.is_number_integer()) fail(key, "expected an integer");
    const std::int64_t v = j.get<std::int64_t>();
    if (v < lo || v > hi) fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }

  glm::vec3 vec3(const Json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 3) fail(key, "expected [x, y, z]");
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = static_cast<float>(number(j[i], key, -1e6, 1e6));
    return v;
  }

  bool boolean(const Json& j, const std::string& key) const {
    if (!j.is_boolean()) fail(key, "expected true or false");
    return j.get<bool>();
  }

  std::string string(const Json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string");
    return j.get<std::string>();
  }

 private:
  std::string where_;
};

void parseCamera(const Parser& p, const Json& cam, SceneDescription& s) {
  p.keys(cam, "camera", {"fovy_degrees", "near", "far", "path"});
  if (cam.contains("fovy_degrees"))
    s.fovy_degrees =
        static_cast<float>(p.number(cam["fovy_degrees"], "camera.fovy_degrees", 1.0, 170.0));
  if (cam.contains("near"))
    s.near = static_cast<float>(p.number(cam["near"], "camera.near", 1e-4, 1e4));
  if (cam.contains("far")) {
    const std::string far = p.string(cam["far"], "camera.far");
    if (far != "infinite" && far != "nudged")
      p.fail("camera.far", "expected \"infinite\" or \"nudged\"");
    s.nudged_far = far == "nudged";
  }
  if (!cam.contains("path") || !cam["path"].is_array() || cam["path"].empty()) {
    p.fail("camera.path", "expected a non-empty array of keyframes");
  }
  for (std::size_t i = 0; i < cam["path"].size(); ++i) {
    const std::string key = "camera.path[" + std::to_string(i) + "]";
    const Json& k = cam["path"][i];
    p.keys(k, key, {"time", "eye", "target", "up"});
    CameraKey c;
    if (k.contains("time")) c.time = p.number(k["time"], key + ".time", 0.0, 1e6);
    if (!k.contains("eye") || !k.contains("target")) p.fail(key, "needs eye and target");
    c.eye = p.vec3(k["eye"], key + ".eye");
    c.target = p.vec3(k["target"], key + ".target");
    if (k.contains("up")) c.up = p.vec3(k["up"], key + ".up");
    if (c.eye == c.target) p.fail(key, "eye and target coincide");
    // A look-at with up along the view direction has no defined roll: NaN everywhere.
    const glm::vec3 view = glm::normalize(c.target - c.eye);
    if (glm::length(c.up) == 0.0f || glm::length(glm::cross(view, glm::normalize(c.up))) < 1e-6f) {
      p.fail(key + ".up",
             "parallel to the view direction (eye to target); the default up is [0, 1, 0]");
    }
    if (!s.camera_path.empty() && c.time <= s.camera_path.back().time)
      p.fail(key + ".time", "must increase");
    s.camera_path.push_back(c);
  }
}

void parseLight(const Parser& p, const Json& light, SceneDescription& s) {
  p.keys(light, "light", {"type", "path", "range"});
  if (light.contains("type")) {
    const std::string type = p.string(light["type"], "light.type");
    if (type != "point" && type != "directional")
      p.fail("light.type", "expected \"point\" or \"directional\"");
    s.directional_light = type == "directional";
  }
  if (light.contains("range")) {
    if (s.directional_light) p.fail("light.range", "a directional light has no range");
    s.light_range = static_cast<float>(p.number(light["range"], "light.range", 1e-3, 1e6));
  }
  if (!light.contains("path") || !light["path"].is_array() || light["path"].empty()) {
    p.fail("light.path", "expected a non-empty array of keyframes");
  }
  for (std::size_t i = 0; i < light["path"].size(); ++i) {
    const std::string key = "light.path[" + std::to_string(i) + "]";
    const Json& k = light["path"][i];
    const char* value_key = s.directional_light ? "direction" : "position";
    p.keys(k, key, {"time", value_key});
    LightKey l;
    if (k.contains("time")) l.time = p.number(k["time"], key + ".time", 0.0, 1e6);
    if (!k.contains(value_key)) p.fail(key, std::string("needs ") + value_key);
    l.value = p.vec3(k[value_key], key + "." + value_key);
    if (s.directional_light && l.value == glm::vec3(0.0f))
      p.fail(key + ".direction", "must not be zero");
    if (!s.light_path.empty() && l.time <= s.light_path.back().time)
      p.fail(key + ".time", "must increase");
    s.light_path.push_back(l);
  }
}

VolumeMethod parseMethod(const Parser& p, const Json& value, const std::string& key) {
  const std::string m = p.string(value, key);
  if (m == "auto") return VolumeMethod::Automatic;
  if (m == "zfail") return VolumeMethod::ZFail;
  if (m == "zpass") return VolumeMethod::ZPass;
  p.fail(key, "expected \"auto\", \"zfail\" or \"zpass\"");
}

void parseShadows(const Parser& p, const Json& j, SceneDescription& s) {
  p.keys(j, "shadows", {"method", "volume_order", "triangle_order", "order_seed"});
  if (j.contains("method")) s.method = parseMethod(p, j["method"], "shadows.method");
  if (j.contains("volume_order")) {
    const auto order = parseVolumeOrder(p.string(j["volume_order"], "shadows.volume_order"));
    if (!order) p.fail("shadows.volume_order", std::string("expected ") + kVolumeOrderNames);
    s.order.volumes = *order;
  }
  if (j.contains("triangle_order")) {
    const auto order = parseTriangleOrder(p.string(j["triangle_order"], "shadows.triangle_order"));
    if (!order) p.fail("shadows.triangle_order", std::string("expected ") + kTriangleOrderNames);
    s.order.triangles = *order;
  }
  if (j.contains("order_seed")) {
    s.order.seed =
        static_cast<std::uint32_t>(p.integer(j["order_seed"], "shadows.order_seed", 0, 4294967295));
  }
}

void parseFloor(const Parser& p, const Json& f, const std::string& k, SceneObject& obj) {
  obj.procedural = ProceduralKind::Floor;
  p.keys(f, k, {"size", "cells"});
  if (f.contains("size"))
    obj.size = static_cast<float>(p.number(f["size"], k + ".size", 0.01, 1e5));
  if (f.contains("cells"))
    obj.cells = static_cast<int>(p.integer(f["cells"], k + ".cells", 1, 1000));
}

void parseTiers(const Parser& p, const Json& t, const std::string& k, SceneObject& obj) {
  obj.procedural = ProceduralKind::Tiers;
  p.keys(t, k, {"rings", "segments", "inner_radius", "step_height", "step_depth", "solid"});
  if (t.contains("rings"))
    obj.rings = static_cast<int>(p.integer(t["rings"], k + ".rings", 1, 100));
  if (t.contains("segments"))
    obj.segments = static_cast<int>(p.integer(t["segments"], k + ".segments", 3, 1000));
  if (t.contains("inner_radius"))
    obj.inner_radius =
        static_cast<float>(p.number(t["inner_radius"], k + ".inner_radius", 0.01, 1e4));
  if (t.contains("step_height"))
    obj.step_height =
        static_cast<float>(p.number(t["step_height"], k + ".step_height", 0.001, 1e3));
  if (t.contains("step_depth"))
    obj.step_depth = static_cast<float>(p.number(t["step_depth"], k + ".step_depth", 0.001, 1e3));
  if (t.contains("solid")) obj.solid = p.boolean(t["solid"], k + ".solid");
}

// A [min, max] pair of lengths at `k`.
void parseRange(const Parser& p, const Json& r, const std::string& k, float& lo, float& hi) {
  if (!r.is_array() || r.size() != 2) p.fail(k, "expected [min, max]");
  lo = static_cast<float>(p.number(r[0], k, 0.001, 1e4));
  hi = static_cast<float>(p.number(r[1], k, 0.001, 1e4));
  if (hi < lo) p.fail(k, "max below min");
}

void parseBoxes(const Parser& p, const Json& b, const std::string& k, SceneObject& obj) {
  obj.procedural = ProceduralKind::Boxes;
  p.keys(b, k, {"count", "seed", "area", "height", "width", "group"});
  if (b.contains("count"))
    obj.count = static_cast<int>(p.integer(b["count"], k + ".count", 1, kMaxBoxes));
  if (b.contains("seed"))
    obj.seed = static_cast<std::uint64_t>(p.integer(b["seed"], k + ".seed", 0, INT64_MAX));
  if (b.contains("area"))
    obj.size = static_cast<float>(p.number(b["area"], k + ".area", 0.01, 1e5));
  if (b.contains("height"))
    parseRange(p, b["height"], k + ".height", obj.min_height, obj.max_height);
  if (b.contains("width")) parseRange(p, b["width"], k + ".width", obj.min_width, obj.max_width);
  if (b.contains("group"))
    obj.group = static_cast<int>(p.integer(b["group"], k + ".group", 0, kMaxBoxGroups));
}

// Placement, animation and shadow casting of an object, whatever its kind.
void parsePlacement(const Parser& p, const Json& o, const std::string& key, SceneObject& obj) {
  if (o.contains("position")) obj.position = p.vec3(o["position"], key + ".position");
  if (o.contains("rotate_y_degrees"))
    obj.rotate_y_degrees =
        static_cast<float>(p.number(o["rotate_y_degrees"], key + ".rotate_y_degrees", -3600, 3600));
  if (o.contains("scale"))
    obj.scale = static_cast<float>(p.number(o["scale"], key + ".scale", 1e-6, 1e6));
  if (o.contains("normalize")) obj.normalize = p.boolean(o["normalize"], key + ".normalize");
  if (o.contains("split"))
    obj.split = static_cast<int>(p.integer(o["split"], key + ".split", 1, 64));
  if (o.contains("animation"))
    obj.animation = static_cast<int>(p.integer(o["animation"], key + ".animation", 0, 1000));
  if (o.contains("time_offset"))
    obj.time_offset = p.number(o["time_offset"], key + ".time_offset", -1e6, 1e6);
  if (o.contains("casts")) obj.casts = p.boolean(o["casts"], key + ".casts");
  if (o.contains("method")) obj.method = parseMethod(p, o["method"], key + ".method");
}

SceneObject parseObject(const Parser& p, const Json& o, const std::string& key) {
  p.keys(o, key,
         {"model", "floor", "tiers", "boxes", "position", "rotate_y_degrees", "scale", "normalize",
          "split", "animation", "time_offset", "casts", "method"});
  SceneObject obj;
  const int kinds =
      o.contains("model") + o.contains("floor") + o.contains("tiers") + o.contains("boxes");
  if (kinds != 1) p.fail(key, "needs exactly one of model, floor, tiers, boxes");
  if (o.contains("model")) {
    obj.model = p.string(o["model"], key + ".model");
  } else if (o.contains("floor")) {
    parseFloor(p, o["floor"], key + ".floor", obj);
  } else if (o.contains("tiers")) {
    parseTiers(p, o["tiers"], key + ".tiers", obj);
  } else {
    parseBoxes(p, o["boxes"], key + ".boxes", obj);
  }
  parsePlacement(p, o, key, obj);
  return obj;
}

// The volumes a casting object gives each frame: one per box (or per group of boxes), else
// split x split.
std::uint64_t volumesOf(const SceneObject& o) {
  if (!o.casts) return 0;
  const auto n = [](int v) { return static_cast<std::uint64_t>(v); };
  if (o.procedural == ProceduralKind::Boxes)
    return o.group > 0 ? n(o.group) * n(o.group) : n(o.count);
  return n(o.split) * n(o.split);
}

// The scene's totals within kMaxSceneTriangles and kMaxSceneVolumes, before anything is built.
void checkSceneBudget(const Parser& p, const SceneDescription& s) {
  std::uint64_t triangles = 0, volumes = 0;
  for (const SceneObject& o : s.objects) {
    triangles += proceduralTriangles(o);
    volumes += volumesOf(o);
  }
  if (triangles > kMaxSceneTriangles) {
    p.fail("objects", "procedural objects of " + std::to_string(triangles) +
                          " triangles in all, above the scene's limit of " +
                          std::to_string(kMaxSceneTriangles));
  }
  if (volumes > kMaxSceneVolumes) {
    p.fail("objects", std::to_string(volumes) +
                          " shadow volumes a frame in all, above the "
                          "scene's limit of " +
                          std::to_string(kMaxSceneVolumes));
  }
}

}  // namespace

SceneDescription parseSceneDescription(const Json& j, const std::string& where,
                                       const std::string& directory) {
  const Parser p(where);
  p.keys(j, "",
         {"name", "resolution", "frames", "frame_time", "camera", "light", "shadows", "objects"});
  SceneDescription s;
  s.directory = directory;
  if (j.contains("name")) s.name = p.string(j["name"], "name");
  if (j.contains("resolution")) {
    const Json& r = j["resolution"];
    if (!r.is_array() || r.size() != 2) p.fail("resolution", "expected [width, height]");
    s.width = static_cast<std::uint32_t>(p.integer(r[0], "resolution", 1, 16384));
    s.height = static_cast<std::uint32_t>(p.integer(r[1], "resolution", 1, 16384));
  }
  if (j.contains("frames"))
    s.frames = static_cast<std::uint32_t>(p.integer(j["frames"], "frames", 1, 100000));
  if (j.contains("frame_time")) s.frame_time = p.number(j["frame_time"], "frame_time", 0.0, 3600.0);
  if (!j.contains("camera")) p.fail("camera", "missing");
  parseCamera(p, j["camera"], s);
  if (!j.contains("light")) p.fail("light", "missing");
  parseLight(p, j["light"], s);
  if (j.contains("shadows")) parseShadows(p, j["shadows"], s);
  if (!j.contains("objects") || !j["objects"].is_array()) p.fail("objects", "expected an array");
  if (j["objects"].size() > static_cast<std::size_t>(kMaxSceneObjects)) {
    p.fail("objects", std::to_string(j["objects"].size()) + " objects, above the limit of " +
                          std::to_string(kMaxSceneObjects));
  }
  for (std::size_t i = 0; i < j["objects"].size(); ++i) {
    s.objects.push_back(parseObject(p, j["objects"][i], "objects[" + std::to_string(i) + "]"));
  }
  checkSceneBudget(p, s);
  return s;
}

std::uint64_t proceduralTriangles(const SceneObject& o) {
  const auto n = [](int v) { return static_cast<std::uint64_t>(v); };
  switch (o.procedural) {
    case ProceduralKind::Floor:
      return 2 * n(o.cells) * n(o.cells);
    case ProceduralKind::Tiers:
      return 12 * n(o.rings) * n(o.segments);  // a box per seat; the solid has fewer
    case ProceduralKind::Boxes:
      return 12 * n(o.count);
    case ProceduralKind::None:
      break;
  }
  return 0;
}

SceneDescription loadSceneDescription(const std::string& path) {
  return parseSceneDescription(config::loadJsonFile(path), path,
                               std::filesystem::path(path).parent_path().string());
}

}  // namespace hsvsim::stimuli
