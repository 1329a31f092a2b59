#include "stimuli/gltf_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

#include <tiny_gltf.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "config/input_file.h"
#include "stimuli/gltf_source.h"

namespace hsvsim::stimuli {
namespace {

// External buffers, read by tinygltf through this: regular files within the model limit.
bool readBuffer(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  try {
    const std::string bytes = config::readInputFile(path, kMaxModelFileBytes);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const config::InputError& e) {
    if (err) *err = e.what();
    return false;
  }
}

// Geometry only: textures are never decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

class Reader {
 public:
  Reader(const tinygltf::Model& m, const std::string& path) : m_(m), path_(path) {}

  [[noreturn]] void fail(const std::string& what) const { throw GltfError(path_ + ": " + what); }

  // Element `i` of accessor `index` as floats (normalized integers mapped to [0, 1]),
  // `components` per element; every offset is checked against the buffer.
  std::vector<float> floats(int index, int components) const {
    const tinygltf::Accessor& a = accessor(index);
    if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)) != components) {
      fail("accessor " + std::to_string(index) + " has the wrong element type");
    }
    const Elements e = elements(a, index);
    std::vector<float> out(a.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < a.count; ++i) {
      const unsigned char* p = e.first + i * e.stride;
      for (int c = 0; c < components; ++c) {
        out[i * components + c] = component(a, index, p + c * e.component_bytes);
      }
    }
    return out;
  }

  std::vector<std::uint32_t> integers(int index) const {
    const tinygltf::Accessor& a = accessor(index);
    if (a.type != TINYGLTF_TYPE_SCALAR && a.type != TINYGLTF_TYPE_VEC4) {
      fail("accessor " + std::to_string(index) + " is not an integer scalar or vec4");
    }
    const int components = a.type == TINYGLTF_TYPE_SCALAR ? 1 : 4;
    const Elements e = elements(a, index);
    std::vector<std::uint32_t> out(a.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < a.count; ++i) {
      for (int c = 0; c < components; ++c) {
        const unsigned char* q = e.first + i * e.stride + c * e.component_bytes;
        switch (a.componentType) {
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            out[i * components + c] = *q;
            break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, q, 2);
            out[i * components + c] = v;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, q, 4);
            out[i * components + c] = v;
            break;
          }
          default:
            fail("accessor " + std::to_string(index) + ": indices must be unsigned integers");
        }
      }
    }
    return out;
  }

  const tinygltf::Accessor& accessor(int index) const {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.accessors.size()) {
      fail("accessor " + std::to_string(index) + " does not exist");
    }
    return m_.accessors[static_cast<std::size_t>(index)];
  }

 private:
  // Where an accessor's elements lie, checked to end inside its buffer view and buffer
  // before anything is allocated for them.
  struct Elements {
    const unsigned char* first;
    std::size_t stride;
    int component_bytes;
  };

  Elements elements(const tinygltf::Accessor& a, int index) const {
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    if (size <= 0 || components <= 0)
      fail("accessor " + std::to_string(index) + " has an invalid type");
    if (a.sparse.isSparse)
      fail("accessor " + std::to_string(index) + ": sparse accessors are not supported");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m_.bufferViews.size()) {
      fail("accessor " + std::to_string(index) + " has no valid buffer view");
    }
    const tinygltf::BufferView& v = m_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m_.buffers.size()) {
      fail("buffer view " + std::to_string(a.bufferView) + " has no valid buffer");
    }
    const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(v.buffer)].data;
    const std::size_t element =
        static_cast<std::size_t>(size) * static_cast<std::size_t>(components);
    const std::size_t stride = v.byteStride != 0 ? v.byteStride : element;
    if (stride < element) {
      fail("buffer view " + std::to_string(a.bufferView) + ": byteStride " +
           std::to_string(stride) + " is below accessor " + std::to_string(index) +
           "'s element size of " + std::to_string(element) + " bytes");
    }
    // The last element must end inside both the view and the buffer; every sum is checked
    // against the buffer's size before it is formed, so none can wrap.
    const std::size_t n = data.size();
    const bool view_fits = v.byteOffset <= n && v.byteLength <= n - v.byteOffset;
    const std::size_t view_end = view_fits ? v.byteOffset + v.byteLength : 0;
    const bool first_fits = view_fits && a.byteOffset <= v.byteLength;
    const std::size_t first = first_fits ? v.byteOffset + a.byteOffset : 0;
    if (!view_fits || !first_fits ||
        (a.count > 0 && ((a.count - 1) > (view_end - first) / stride ||
                         (a.count - 1) * stride + element > view_end - first))) {
      fail("accessor " + std::to_string(index) + ": " + std::to_string(a.count) +
           " elements reach past the end of buffer view " + std::to_string(a.bufferView) +
           " or its buffer");
    }
    return {data.data() + first, stride, size};
  }

  float component(const tinygltf::Accessor& a, int index, const unsigned char* p) const {
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        if (!std::isfinite(f)) fail("accessor " + std::to_string(index) + ": non-finite value");
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return a.normalized ? *p / 255.0f : *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? v / 65535.0f : v;
      }
      default:
        fail("accessor " + std::to_string(index) + ": component type " +
             std::to_string(a.componentType) +
             " is not supported here (FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT)");
    }
  }

  const tinygltf::Model& m_;
  const std::string& path_;
};

glm::mat4 localMatrix(const tinygltf::Node& n, const glm::vec3* t, const glm::quat* r,
                      const glm::vec3* s) {
  if (n.matrix.size() == 16 && !t && !r && !s) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);
    return m;
  }
  glm::vec3 translation(0.0f), scale(1.0f);
  glm::quat rotation(1.0f, 0.0f, 0.0f, 0.0f);
  if (n.translation.size() == 3)
    translation = {n.translation[0], n.translation[1], n.translation[2]};
  if (n.rotation.size() == 4) {
    rotation = glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                         static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
  }
  if (n.scale.size() == 3) scale = {n.scale[0], n.scale[1], n.scale[2]};
  if (t) translation = *t;
  if (r) rotation = *r;
  if (s) scale = *s;
  const glm::mat4 T = glm::translate(glm::mat4(1.0f), translation);
  return T * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

// The animated translation, rotation and scale of each node at a time (null where the
// animation leaves the node's own).
struct AnimatedTrs {
  std::vector<std::unique_ptr<glm::vec3>> translation, scale;
  std::vector<std::unique_ptr<glm::quat>> rotation;
};

// One channel's value at `time` into `trs` (LINEAR and STEP; CUBICSPLINE takes the values).
void sampleChannel(const Reader& reader, const tinygltf::Animation& a,
                   const tinygltf::AnimationChannel& ch, double time, AnimatedTrs& trs) {
  if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= a.samplers.size()) {
    reader.fail("animation channel with an invalid sampler");
  }
  const tinygltf::AnimationSampler& s = a.samplers[static_cast<std::size_t>(ch.sampler)];
  const int comps = ch.target_path == "rotation" ? 4 : 3;
  if (ch.target_path != "rotation" && ch.target_path != "translation" &&
      ch.target_path != "scale") {
    return;  // morph weights do not move positions we use
  }
  const std::vector<float> times = reader.floats(s.input, 1);
  const std::vector<float> values = reader.floats(s.output, comps);
  const bool cubic = s.interpolation == "CUBICSPLINE";
  const std::size_t keys = times.size();
  if (keys == 0 || values.size() != keys * comps * (cubic ? 3 : 1)) {
    reader.fail("animation sampler with mismatched input and output counts");
  }
  auto value = [&](std::size_t k, int c) {
    return values[(cubic ? 3 * k + 1 : k) * comps + static_cast<std::size_t>(c)];
  };
  std::size_t k = 0;
  const float t = static_cast<float>(
      std::clamp(time, static_cast<double>(times.front()), static_cast<double>(times.back())));
  while (k + 1 < keys && times[k + 1] <= t) ++k;
  const std::size_t k1 = std::min(k + 1, keys - 1);
  const float span = times[k1] - times[k];
  const float u = s.interpolation == "STEP" || span <= 0.0f ? 0.0f : (t - times[k]) / span;
  const std::size_t node = static_cast<std::size_t>(ch.target_node);
  if (comps == 4) {
    const glm::quat q0(value(k, 3), value(k, 0), value(k, 1), value(k, 2));
    const glm::quat q1(value(k1, 3), value(k1, 0), value(k1, 1), value(k1, 2));
    trs.rotation[node] = std::make_unique<glm::quat>(glm::normalize(glm::slerp(q0, q1, u)));
  } else {
    const glm::vec3 v0(value(k, 0), value(k, 1), value(k, 2));
    const glm::vec3 v1(value(k1, 0), value(k1, 1), value(k1, 2));
    auto& slot = ch.target_path == "translation" ? trs.translation[node] : trs.scale[node];
    slot = std::make_unique<glm::vec3>(v0 + u * (v1 - v0));
  }
}

AnimatedTrs animatedTrs(const tinygltf::Model& m, const Reader& reader, double time,
                        int animation) {
  const std::size_t n = m.nodes.size();
  AnimatedTrs trs;
  trs.translation.resize(n);
  trs.scale.resize(n);
  trs.rotation.resize(n);
  if (animation < 0 || static_cast<std::size_t>(animation) >= m.animations.size()) return trs;
  const tinygltf::Animation& a = m.animations[static_cast<std::size_t>(animation)];
  for (const tinygltf::AnimationChannel& ch : a.channels) {
    if (ch.target_node < 0 || static_cast<std::size_t>(ch.target_node) >= n) continue;
    sampleChannel(reader, a, ch, time, trs);
  }
  return trs;
}

// Every node's global transform, from the scene's roots down; `reached` says which nodes the
// scene holds. A cycle or a node reached twice is an error.
struct NodeTransforms {
  std::vector<glm::mat4> global;
  std::vector<int> reached;
};

NodeTransforms nodeTransforms(const tinygltf::Model& m, const Reader& reader,
                              const AnimatedTrs& trs) {
  const std::size_t n = m.nodes.size();
  NodeTransforms out{std::vector<glm::mat4>(n, glm::mat4(1.0f)), std::vector<int>(n, 0)};
  std::function<void(int, const glm::mat4&, int)> visit = [&](int index, const glm::mat4& parent,
                                                              int depth) {
    if (index < 0 || static_cast<std::size_t>(index) >= n)
      reader.fail("node " + std::to_string(index) + " does not exist");
    const std::size_t i = static_cast<std::size_t>(index);
    if (out.reached[i] || depth > 256) reader.fail("the node hierarchy is not a tree");
    out.reached[i] = 1;
    const tinygltf::Node& node = m.nodes[i];
    out.global[i] = parent * localMatrix(node, trs.translation[i].get(), trs.rotation[i].get(),
                                         trs.scale[i].get());
    for (int child : node.children) visit(child, out.global[i], depth + 1);
  };
  std::vector<int> roots;
  if (!m.scenes.empty()) {
    const int scene =
        m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size()
            ? m.defaultScene
            : 0;
    roots = m.scenes[static_cast<std::size_t>(scene)].nodes;
  } else {
    for (std::size_t i = 0; i < n; ++i) roots.push_back(static_cast<int>(i));
  }
  for (int r : roots) visit(r, glm::mat4(1.0f), 0);
  return out;
}

// The joint matrices of a skinned node (global joint transform times inverse bind matrix);
// empty for a node without a skin.
std::vector<glm::mat4> jointMatrices(const tinygltf::Model& m, const Reader& reader,
                                     std::size_t node_index, const std::vector<glm::mat4>& global) {
  const tinygltf::Node& node = m.nodes[node_index];
  std::vector<glm::mat4> joints;
  if (node.skin < 0) return joints;
  if (static_cast<std::size_t>(node.skin) >= m.skins.size())
    reader.fail("node " + std::to_string(node_index) + " names a missing skin");
  const tinygltf::Skin& skin = m.skins[static_cast<std::size_t>(node.skin)];
  std::vector<float> ibm;
  if (skin.inverseBindMatrices >= 0) ibm = reader.floats(skin.inverseBindMatrices, 16);
  if (!ibm.empty() && ibm.size() != skin.joints.size() * 16)
    reader.fail("skin with mismatched inverse bind matrices");
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const int joint = skin.joints[j];
    if (joint < 0 || static_cast<std::size_t>(joint) >= global.size())
      reader.fail("skin joint " + std::to_string(joint) + " does not exist");
    glm::mat4 inverse_bind(1.0f);
    if (!ibm.empty()) inverse_bind = glm::make_mat4(&ibm[j * 16]);
    joints.push_back(global[static_cast<std::size_t>(joint)] * inverse_bind);
  }
  return joints;
}

// A primitive's vertices in world space: by the node's transform, or skinned by its joints
// where the primitive has joints and weights.
std::vector<glm::vec3> worldPositions(const Reader& reader, const tinygltf::Primitive& prim,
                                      const std::string& mesh_name, std::size_t node_index,
                                      const glm::mat4& node_transform,
                                      const std::vector<glm::mat4>& joints) {
  const auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end())
    reader.fail("a primitive of mesh " + mesh_name + " has no POSITION");
  const std::vector<float> p = reader.floats(pos_it->second, 3);
  const std::size_t vertices = p.size() / 3;
  std::vector<glm::vec3> world(vertices);
  const auto j_it = prim.attributes.find("JOINTS_0"), w_it = prim.attributes.find("WEIGHTS_0");
  const bool skinned =
      !joints.empty() && j_it != prim.attributes.end() && w_it != prim.attributes.end();
  std::vector<std::uint32_t> jv;
  std::vector<float> wv;
  if (skinned) {
    jv = reader.integers(j_it->second);
    wv = reader.floats(w_it->second, 4);
    if (jv.size() != vertices * 4 || wv.size() != vertices * 4)
      reader.fail("skinning attributes do not match the positions");
  }
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::vec4 local(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1.0f);
    glm::mat4 transform = node_transform;
    if (skinned) {
      transform = glm::mat4(0.0f);
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t joint = jv[4 * v + static_cast<std::size_t>(k)];
        if (joint >= joints.size())
          reader.fail("a vertex names joint " + std::to_string(joint) + " beyond the skin");
        transform += wv[4 * v + static_cast<std::size_t>(k)] * joints[joint];
      }
    }
    world[v] = glm::vec3(transform * local);
    if (!std::isfinite(world[v].x) || !std::isfinite(world[v].y) || !std::isfinite(world[v].z)) {
      reader.fail("mesh " + mesh_name + ": node " + std::to_string(node_index) +
                  "'s transform takes vertex " + std::to_string(v) +
                  " to a non-finite position (beyond single precision)");
    }
  }
  return world;
}

// A primitive's vertex indices, checked against its `vertices`; 0..vertices-1 without any.
std::vector<std::uint32_t> primitiveIndices(const Reader& reader, const tinygltf::Primitive& prim,
                                            std::size_t vertices, const std::string& mesh_name) {
  std::vector<std::uint32_t> idx;
  if (prim.indices >= 0) {
    idx = reader.integers(prim.indices);
  } else {
    idx.resize(vertices);
    for (std::size_t v = 0; v < vertices; ++v) idx[v] = static_cast<std::uint32_t>(v);
  }
  for (std::uint32_t i : idx) {
    if (i >= vertices)
      reader.fail("index " + std::to_string(i) + " beyond the " + std::to_string(vertices) +
                  " vertices of mesh " + mesh_name);
  }
  return idx;
}

// The triangles of a list, strip or fan of vertices numbered from `base`, in one winding.
void appendTriangles(int mode, const std::vector<std::uint32_t>& idx, std::uint32_t base,
                     PosedMesh& posed) {
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    posed.triangles.push_back({base + a, base + b, base + c});
  };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // Every other triangle swaps two vertices to keep one winding.
    for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
      if (i % 2 == 0) {
        add(idx[i], idx[i + 1], idx[i + 2]);
      } else {
        add(idx[i + 1], idx[i], idx[i + 2]);
      }
    }
  } else {
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) add(idx[0], idx[i], idx[i + 1]);
  }
}

// The mesh of a node in world space: every triangle primitive's triangles.
PosedMesh posedMesh(const tinygltf::Model& m, const Reader& reader, std::size_t node_index,
                    const std::vector<glm::mat4>& global) {
  const tinygltf::Node& node = m.nodes[node_index];
  if (static_cast<std::size_t>(node.mesh) >= m.meshes.size())
    reader.fail("node " + std::to_string(node_index) + " names a missing mesh");
  const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
  const std::vector<glm::mat4> joints = jointMatrices(m, reader, node_index, global);
  PosedMesh posed;
  posed.name = mesh.name.empty() ? "mesh" + std::to_string(node.mesh) : mesh.name;
  for (const tinygltf::Primitive& prim : mesh.primitives) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      continue;  // points and lines cast no shadow
    }
    const std::vector<glm::vec3> world =
        worldPositions(reader, prim, posed.name, node_index, global[node_index], joints);
    const std::vector<std::uint32_t> idx = primitiveIndices(reader, prim, world.size(), posed.name);
    const std::uint32_t base = static_cast<std::uint32_t>(posed.positions.size());
    posed.positions.insert(posed.positions.end(), world.begin(), world.end());
    appendTriangles(mode, idx, base, posed);
  }
  return posed;
}

}  // namespace

GltfModel::~GltfModel() = default;
GltfModel::GltfModel(GltfModel&&) noexcept = default;
GltfModel& GltfModel::operator=(GltfModel&&) noexcept = default;

GltfModel GltfModel::load(const std::string& path) {
  const GltfSource source = readGltfSource(path);
  GltfModel g;
  g.path_ = path;
  g.model_ = std::make_unique<tinygltf::Model>();
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &readBuffer,
                         &tinygltf::WriteWholeFile, nullptr});
  const std::string base = std::filesystem::path(path).parent_path().string();
  std::string err, warn;
  bool ok = false;
  try {
    ok = source.binary
             ? loader.LoadBinaryFromMemory(
                   g.model_.get(), &err, &warn,
                   reinterpret_cast<const unsigned char*>(source.bytes.data()),
                   static_cast<unsigned int>(source.bytes.size()), base)
             : loader.LoadASCIIFromString(g.model_.get(), &err, &warn, source.json.data(),
                                          static_cast<unsigned int>(source.json.size()), base);
  } catch (const std::exception& e) {
    throw GltfError(path + ": " + e.what());
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw GltfError(path + ": " + (err.empty() ? "cannot be loaded" : err));
  }
  std::size_t missing_images = 0;
  std::size_t start = 0;
  while (start < warn.size()) {
    const std::size_t end = std::min(warn.find('\n', start), warn.size());
    const std::string line = warn.substr(start, end - start);
    if (line.rfind("File not found", 0) == 0) {
      ++missing_images;
    } else if (!line.empty() && line.rfind("Failed to load external 'uri' for image", 0) != 0) {
      g.warnings_.push_back(path + ": " + line);
    }
    start = end + 1;
  }
  // The models hsvsim ships leave their textures out on purpose, as their PROVENANCE.md
  // says: only a model of the user's is warned of.
  const bool shipped =
      std::filesystem::exists(std::filesystem::path(path).parent_path() / "PROVENANCE.md");
  if (missing_images > 0 && !shipped) {
    g.warnings_.push_back(path + ": " + std::to_string(missing_images) +
                          " texture file(s) missing, ignored (only geometry is used)");
  }
  g.pose(0.0);  // validates the geometry now rather than at the first frame
  return g;
}

int GltfModel::animationCount() const {
  return static_cast<int>(model_->animations.size());
}

double GltfModel::animationDuration(int animation) const {
  if (animation < 0 || animation >= animationCount()) return 0.0;
  const Reader reader(*model_, path_);
  double end = 0.0;
  for (const auto& s : model_->animations[static_cast<std::size_t>(animation)].samplers) {
    const auto t = reader.floats(s.input, 1);
    if (!t.empty()) end = std::max(end, static_cast<double>(t.back()));
  }
  return end;
}

std::vector<PosedMesh> GltfModel::pose(double time, int animation) const {
  const tinygltf::Model& m = *model_;
  const Reader reader(m, path_);
  const NodeTransforms transforms =
      nodeTransforms(m, reader, animatedTrs(m, reader, time, animation));
  std::vector<PosedMesh> out;
  for (std::size_t ni = 0; ni < m.nodes.size(); ++ni) {
    if (!transforms.reached[ni] || m.nodes[ni].mesh < 0) continue;
    PosedMesh posed = posedMesh(m, reader, ni, transforms.global);
    if (!posed.triangles.empty()) out.push_back(std::move(posed));
  }
  return out;
}

}  // namespace hsvsim::stimuli
