#include "stimuli/walkthrough.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "config/data_directory.h"
#include "stimuli/box_mesh.h"
#include "stimuli/stepped_tiers.h"

namespace hsvsim::stimuli {
namespace {

constexpr float kPi = 3.14159265358979f;

std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
float uniform(std::uint64_t& state, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(splitmix(state) >> 40) * (1.0f / 16777216.0f);
}

// A box as a prism between two quads of corners a (bottom) and a + height.
void addPrism(PosedMesh& m, const std::array<glm::vec3, 4>& base, float height) {
  const std::uint32_t b = static_cast<std::uint32_t>(m.positions.size());
  for (const auto& p : base) m.positions.push_back(p);
  for (const auto& p : base) m.positions.push_back(p + glm::vec3(0.0f, height, 0.0f));
  // base is counter-clockwise seen from above.
  m.triangles.push_back({b + 0, b + 2, b + 1});
  m.triangles.push_back({b + 0, b + 3, b + 2});
  m.triangles.push_back({b + 4, b + 5, b + 6});
  m.triangles.push_back({b + 4, b + 6, b + 7});
  for (std::uint32_t i = 0; i < 4; ++i) {
    const std::uint32_t j = (i + 1) % 4;
    m.triangles.push_back({b + i, b + j, b + 4 + j});
    m.triangles.push_back({b + i, b + 4 + j, b + 4 + i});
  }
}

// Random boxes over an area x area square, some lifted off the ground: each box its own
// mesh, or with `group` the boxes whose corner lies in each cell of a group x group grid
// over the area as one mesh (one caster, whose bounds hold them all).
std::vector<PosedMesh> makeBoxes(const SceneObject& o) {
  const int cells = std::max(o.group, 1);
  std::vector<PosedMesh> grouped(o.group > 0 ? static_cast<std::size_t>(cells * cells) : 0);
  std::vector<PosedMesh> out;
  // The grid cell of a position in [-0.5, 0.5) of the area, along one side.
  auto cell = [cells](float t) {
    return std::clamp(static_cast<int>((t + 0.5f) * static_cast<float>(cells)), 0, cells - 1);
  };
  std::uint64_t state = o.seed;
  for (int i = 0; i < o.count; ++i) {
    const float u = uniform(state, -0.5f, 0.5f), v = uniform(state, -0.5f, 0.5f);
    const float x = u * o.size, z = v * o.size;
    const float w = uniform(state, o.min_width, o.max_width),
                d = uniform(state, o.min_width, o.max_width);
    const float h = uniform(state, o.min_height, o.max_height);
    const float lift = uniform(state, 0.0f, 1.0f) < 0.3f ? uniform(state, 0.2f, 2.0f) : 0.0f;
    const glm::vec3 lo(x, lift, z), hi(x + w, lift + h, z + d);
    if (o.group == 0) {
      PosedMesh box;
      box.name = "box" + std::to_string(i);
      appendBox(box, lo, hi);
      out.push_back(std::move(box));
      continue;
    }
    const int c = cell(v) * cells + cell(u);
    PosedMesh& group = grouped[static_cast<std::size_t>(c)];
    group.name = "group" + std::to_string(c);
    appendBox(group, lo, hi);
  }
  for (PosedMesh& g : grouped) {
    if (!g.triangles.empty()) out.push_back(std::move(g));
  }
  return out;
}

// Procedural geometry; boxes come one mesh per box (or per group), each its own volume.
std::vector<PosedMesh> makeProcedural(const SceneObject& o) {
  std::vector<PosedMesh> out;
  PosedMesh m;
  switch (o.procedural) {
    case ProceduralKind::Floor: {
      m.name = "floor";
      const int n = o.cells;
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
          m.positions.push_back({o.size * (static_cast<float>(i) / static_cast<float>(n) - 0.5f),
                                 0.0f,
                                 o.size * (static_cast<float>(j) / static_cast<float>(n) - 0.5f)});
        }
      }
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const std::uint32_t a = static_cast<std::uint32_t>(j * (n + 1) + i);
          const std::uint32_t row = static_cast<std::uint32_t>(n + 1);
          // Counter-clockwise seen from above (+y).
          m.triangles.push_back({a, a + row, a + row + 1});
          m.triangles.push_back({a, a + row + 1, a + 1});
        }
      }
      break;
    }
    case ProceduralKind::Tiers: {
      m.name = "tiers";
      if (o.solid) {
        appendSteppedTiers(m, {o.rings, o.segments, o.inner_radius, o.step_height, o.step_depth});
        break;
      }
      for (int r = 0; r < o.rings; ++r) {
        const float r0 = o.inner_radius + static_cast<float>(r) * o.step_depth,
                    r1 = r0 + o.step_depth;
        for (int s = 0; s < o.segments; ++s) {
          // A half ring of seats facing the centre.
          const float a0 = kPi * static_cast<float>(s) / static_cast<float>(o.segments);
          const float a1 = kPi * static_cast<float>(s + 1) / static_cast<float>(o.segments);
          const std::array<glm::vec3, 4> base = {
              glm::vec3(r0 * std::cos(a0), 0.0f, -r0 * std::sin(a0)),
              glm::vec3(r1 * std::cos(a0), 0.0f, -r1 * std::sin(a0)),
              glm::vec3(r1 * std::cos(a1), 0.0f, -r1 * std::sin(a1)),
              glm::vec3(r0 * std::cos(a1), 0.0f, -r0 * std::sin(a1))};
          addPrism(m, base, static_cast<float>(r + 1) * o.step_height);
        }
      }
      break;
    }
    case ProceduralKind::Boxes:
      return makeBoxes(o);
    case ProceduralKind::None:
      return out;
  }
  out.push_back(std::move(m));
  return out;
}

// The triangles of `m` split into a grid of split x split cells over its xz extent, by
// centroid: one mesh (and so one shadow volume) per non-empty cell.
std::vector<PosedMesh> splitMesh(const PosedMesh& m, int split) {
  if (split <= 1) return {m};
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  std::vector<PosedMesh> cells(static_cast<std::size_t>(split * split));
  for (const auto& t : m.triangles) {
    const glm::vec3 c = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0f;
    auto cell = [&](float v, float a, float b) {
      const int i = b > a ? static_cast<int>((v - a) / (b - a) * static_cast<float>(split)) : 0;
      return std::clamp(i, 0, split - 1);
    };
    PosedMesh& out =
        cells[static_cast<std::size_t>(cell(c.z, lo.z, hi.z)) * static_cast<std::size_t>(split) +
              static_cast<std::size_t>(cell(c.x, lo.x, hi.x))];
    const std::uint32_t base = static_cast<std::uint32_t>(out.positions.size());
    for (int k = 0; k < 3; ++k) out.positions.push_back(m.positions[t[k]]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  std::vector<PosedMesh> out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].triangles.empty()) continue;
    cells[i].name = m.name + ".cell" + std::to_string(i);
    out.push_back(std::move(cells[i]));
  }
  return out;
}

template <typename Key, typename Value>
Value interpolate(const std::vector<Key>& path, double t, Value Key::*member) {
  if (t <= path.front().time) return path.front().*member;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (t < path[i + 1].time) {
      const float u = static_cast<float>((t - path[i].time) / (path[i + 1].time - path[i].time));
      return path[i].*member + u * (path[i + 1].*member - path[i].*member);
    }
  }
  return path.back().*member;
}

std::string scenesDirectory() {
  return (config::dataDirectory() / "scenes").string();
}

}  // namespace

Walkthrough::Walkthrough(SceneDescription scene) : scene_(std::move(scene)) {
  for (const SceneObject& o : scene_.objects) {
    procedural_.push_back(makeProcedural(o));
    if (o.model.empty() || models_.count(o.model)) continue;
    const std::string path = (std::filesystem::path(scene_.directory) / o.model).string();
    std::shared_ptr<GltfModel> model;
    try {
      model = std::make_shared<GltfModel>(GltfModel::load(path));
    } catch (const config::InputError& e) {
      throw GltfError(std::string(e.what()) + " (objects[" +
                      std::to_string(&o - scene_.objects.data()) + "].model)");
    }
    warnings_.insert(warnings_.end(), model->warnings().begin(), model->warnings().end());
    models_[o.model] = std::move(model);
  }
  checkTriangleBudget();
}

void Walkthrough::checkTriangleBudget() const {
  std::map<std::string, std::uint64_t> model_triangles;
  for (const auto& [name, model] : models_) {
    std::uint64_t n = 0;
    for (const PosedMesh& m : model->pose()) n += m.triangles.size();
    model_triangles[name] = n;
  }
  std::uint64_t triangles = 0;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    const SceneObject& o = scene_.objects[i];
    triangles += o.model.empty() ? proceduralTriangles(o) : model_triangles.at(o.model);
    if (triangles > kMaxSceneTriangles) {
      throw SceneError(scene_.name + ": objects[" + std::to_string(i) +
                       "]: the scene's objects reach " + std::to_string(triangles) +
                       " triangles, above its limit of " + std::to_string(kMaxSceneTriangles) +
                       " (docs/limits.md)");
    }
  }
}

std::vector<SceneMesh> Walkthrough::meshes(std::uint32_t index) const {
  std::vector<SceneMesh> out;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    const SceneObject& o = scene_.objects[i];
    std::vector<PosedMesh> parts;
    float normalize = 1.0f;
    glm::vec3 lift(0.0f);
    if (o.model.empty()) {
      parts = procedural_[i];
    } else {
      const GltfModel& model = *models_.at(o.model);
      const double duration = model.animationDuration(o.animation);
      double t = o.time_offset + time(index);
      if (duration > 0.0) t = std::fmod(std::fmod(t, duration) + duration, duration);
      parts = model.pose(t, o.animation);
      if (o.normalize) {
        // Unit height standing on y = 0, from the bind pose so that animation keeps scale.
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const auto& m : model.pose(0.0, o.animation)) {
          for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
        normalize = hi.y > lo.y ? 1.0f / (hi.y - lo.y) : 1.0f;
        lift = glm::vec3(-0.5f * (lo.x + hi.x), -lo.y, -0.5f * (lo.z + hi.z));
      }
    }
    const glm::mat4 place = glm::translate(glm::mat4(1.0f), o.position) *
                            glm::rotate(glm::mat4(1.0f), glm::radians(o.rotate_y_degrees),
                                        glm::vec3(0.0f, 1.0f, 0.0f)) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(o.scale * normalize)) *
                            glm::translate(glm::mat4(1.0f), lift);
    for (PosedMesh& m : parts) {
      for (auto& p : m.positions) p = glm::vec3(place * glm::vec4(p, 1.0f));
      for (PosedMesh& piece : splitMesh(m, o.split)) {
        std::string origin = "objects[" + std::to_string(i) + "] (" +
                             (o.model.empty() ? "" : o.model + ", ") + "mesh " + piece.name + ")";
        out.push_back({std::move(piece), o.casts, o.method, std::move(origin)});
      }
    }
  }
  return out;
}

Camera Walkthrough::camera(std::uint32_t index) const {
  Camera c;
  const double t = time(index);
  c.eye = interpolate(scene_.camera_path, t, &CameraKey::eye);
  c.target = interpolate(scene_.camera_path, t, &CameraKey::target);
  c.up = interpolate(scene_.camera_path, t, &CameraKey::up);
  c.fovy_radians = scene_.fovy_degrees * kPi / 180.0f;
  c.near = scene_.near;
  c.far_epsilon = scene_.nudged_far ? 2.4e-7f : 0.0f;
  return c;
}

glm::vec4 Walkthrough::light(std::uint32_t index) const {
  const glm::vec3 v = interpolate(scene_.light_path, time(index), &LightKey::value);
  return scene_.directional_light ? glm::vec4(glm::normalize(v), 0.0f) : glm::vec4(v, 1.0f);
}

golden::Frame Walkthrough::frame(std::uint32_t index) const {
  return buildFrame(meshes(index), camera(index), light(index), scene_.width, scene_.height, index,
                    {scene_.method, scene_.light_range, scene_.order});
}

std::vector<std::string> builtInSceneNames() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(scenesDirectory())) {
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

SceneDescription resolveScene(const std::string& file_or_name) {
  return loadSceneDescription(sceneFilePath(file_or_name));
}

std::string sceneFilePath(const std::string& file_or_name) {
  // The non-throwing tests: a name too long for a path is not there.
  std::error_code error;
  if (std::filesystem::exists(file_or_name, error) &&
      !std::filesystem::is_directory(file_or_name, error)) {
    return file_or_name;
  }
  std::string builtin = scenesDirectory() + "/" + file_or_name + ".json";
  if (file_or_name.find('/') == std::string::npos && std::filesystem::exists(builtin, error)) {
    return builtin;
  }
  std::string names;
  for (const auto& n : builtInSceneNames()) names += (names.empty() ? "" : ", ") + n;
  throw SceneError(file_or_name + ": no such scene file or built-in scene (built-in: " + names +
                   ")");
}

}  // namespace hsvsim::stimuli
