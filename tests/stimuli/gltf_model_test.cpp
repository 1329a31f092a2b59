// glTF loading: node transforms, every index type, strips and fans, skinning at two
// animation times, the checked-in models, and each malformed-file class with its error.

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "stimuli/gltf_model.h"

namespace hsvsim::stimuli {
namespace {

using Json = nlohmann::json;

std::string base64(const std::vector<unsigned char>& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t n = (in[i] << 16) | (i + 1 < in.size() ? in[i + 1] << 8 : 0) |
                            (i + 2 < in.size() ? in[i + 2] : 0);
    out += t[(n >> 18) & 63];
    out += t[(n >> 12) & 63];
    out += i + 1 < in.size() ? t[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? t[n & 63] : '=';
  }
  return out;
}

// Builds a glTF document with one buffer holding the appended blobs.
struct Builder {
  std::vector<unsigned char> bin;
  Json doc = Json::parse(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                             "bufferViews": [], "accessors": [], "meshes": [], "nodes": []})");

  template <typename T>
  int accessor(const std::vector<T>& values, int component_type, const char* type,
               bool normalized = false) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + values.size() * sizeof(T));
    std::memcpy(&bin[offset], values.data(), values.size() * sizeof(T));
    const int components =
        std::string(type) == "SCALAR"
            ? 1
            : (std::string(type) == "VEC3" ? 3 : (std::string(type) == "VEC4" ? 4 : 16));
    doc["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    Json a = {{"bufferView", doc["bufferViews"].size() - 1},
              {"componentType", component_type},
              {"count", values.size() / static_cast<std::size_t>(components)},
              {"type", type}};
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size() - 1);
  }

  std::string write(const std::string& name) {
    doc["buffers"] =
        Json::array({{{"byteLength", bin.size()},
                      {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    std::string path = (std::filesystem::temp_directory_path() /
                        ("hsvsim_gltf_" + std::to_string(::getpid()) + "_" + name + ".gltf"))
                           .string();
    std::ofstream(path) << doc.dump();
    return path;
  }
};

const std::vector<float> kQuad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};

std::string errorOf(const std::string& path) {
  try {
    GltfModel::load(path);
  } catch (const GltfError& e) {
    return e.what();
  }
  return "";
}

TEST(GltfModel, EveryIndexTypeAndNoIndices) {
  for (int type : {5121, 5123, 5125, 0}) {
    Builder b;
    const int pos = b.accessor(kQuad, 5126, "VEC3");
    Json prim = {{"attributes", {{"POSITION", pos}}}};
    if (type == 5121)
      prim["indices"] = b.accessor(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, type, "SCALAR");
    if (type == 5123)
      prim["indices"] = b.accessor(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, type, "SCALAR");
    if (type == 5125)
      prim["indices"] = b.accessor(std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}, type, "SCALAR");
    b.doc["meshes"].push_back({{"primitives", {prim}}});
    b.doc["nodes"].push_back({{"mesh", 0}});
    const auto meshes = GltfModel::load(b.write("index" + std::to_string(type))).pose();
    ASSERT_EQ(meshes.size(), 1u);
    EXPECT_EQ(meshes[0].triangles.size(), type == 0 ? 1u : 2u) << type;
    if (type != 0) {
      EXPECT_EQ(meshes[0].triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
    }
  }
}

TEST(GltfModel, StripsAndFansKeepOneWinding) {
  for (int mode : {5, 6}) {
    Builder b;
    const int pos = b.accessor(kQuad, 5126, "VEC3");
    const std::vector<std::uint16_t> order =
        mode == 5 ? std::vector<std::uint16_t>{0, 1, 3, 2} : std::vector<std::uint16_t>{0, 1, 2, 3};
    b.doc["meshes"].push_back({{"primitives",
                                {{{"attributes", {{"POSITION", pos}}},
                                  {"mode", mode},
                                  {"indices", b.accessor(order, 5123, "SCALAR")}}}}});
    b.doc["nodes"].push_back({{"mesh", 0}});
    const auto m = GltfModel::load(b.write("mode" + std::to_string(mode))).pose();
    ASSERT_EQ(m[0].triangles.size(), 2u);
    for (const auto& t : m[0].triangles) {
      const glm::vec3 n = glm::cross(m[0].positions[t[1]] - m[0].positions[t[0]],
                                     m[0].positions[t[2]] - m[0].positions[t[0]]);
      EXPECT_GT(n.z, 0.0f) << "mode " << mode << ": every triangle counter-clockwise";
    }
  }
}

TEST(GltfModel, NodeHierarchyComposesMatrixAndTrs) {
  Builder b;
  const int pos = b.accessor(kQuad, 5126, "VEC3");
  b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}});
  // Root: translation (10, 0, 0); child: matrix scaling by 2; grandchild with the mesh,
  // rotated 90 degrees about z.
  b.doc["nodes"].push_back({{"translation", {10, 0, 0}}, {"children", {1}}});
  b.doc["nodes"].push_back(
      {{"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}}, {"children", {2}}});
  b.doc["nodes"].push_back({{"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}, {"mesh", 0}});
  const auto m = GltfModel::load(b.write("hierarchy")).pose();
  // (1, 0, 0) -> rotate -> (0, 1, 0) -> scale -> (0, 2, 0) -> translate -> (10, 2, 0).
  EXPECT_NEAR(m[0].positions[1].x, 10.0f, 1e-5);
  EXPECT_NEAR(m[0].positions[1].y, 2.0f, 1e-5);
}

TEST(GltfModel, SkinnedMeshFollowsItsAnimation) {
  Builder b;
  const int pos = b.accessor(kQuad, 5126, "VEC3");
  const int joints = b.accessor(std::vector<std::uint8_t>(16, 0), 5121, "VEC4");
  const int weights =
      b.accessor(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 5126, "VEC4");
  const int ibm =
      b.accessor(std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 5126, "MAT4");
  const int times = b.accessor(std::vector<float>{0, 1}, 5126, "SCALAR");
  const int moves = b.accessor(std::vector<float>{0, 0, 0, 0, 4, 0}, 5126, "VEC3");
  b.doc["meshes"].push_back(
      {{"primitives",
        {{{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}}}}});
  b.doc["scenes"][0]["nodes"] = {0, 1};
  b.doc["nodes"].push_back({{"mesh", 0}, {"skin", 0}});
  b.doc["nodes"].push_back({{"name", "joint"}});
  b.doc["skins"] =
      Json::parse("[{\"joints\": [1], \"inverseBindMatrices\": " + std::to_string(ibm) + "}]");
  b.doc["animations"] = Json::parse("[{\"samplers\": [{\"input\": " + std::to_string(times) +
                                    ", \"output\": " + std::to_string(moves) +
                                    "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, "
                                    "\"path\": \"translation\"}}]}]");
  const GltfModel model = GltfModel::load(b.write("skin"));
  EXPECT_DOUBLE_EQ(model.animationDuration(0), 1.0);
  EXPECT_NEAR(model.pose(0.0)[0].positions[2].y, 1.0f, 1e-6);
  EXPECT_NEAR(model.pose(0.5)[0].positions[2].y, 3.0f, 1e-6);
  EXPECT_NEAR(model.pose(7.0)[0].positions[2].y, 5.0f, 1e-6) << "clamped to the last key";
}

TEST(GltfModel, CheckedInModelsLoad) {
  const std::string root = HSVSIM_MODELS_DIR;
  const GltfModel box = GltfModel::load(root + "/Box/Box.gltf");
  EXPECT_EQ(box.pose()[0].triangles.size(), 12u);
  EXPECT_TRUE(box.warnings().empty());
  // A shipped model's textures are left out on purpose (its PROVENANCE.md): no warning.
  EXPECT_TRUE(GltfModel::load(root + "/Duck/Duck.gltf").warnings().empty());
  const GltfModel man = GltfModel::load(root + "/CesiumMan/CesiumMan.gltf");
  const auto a = man.pose(0.0), b = man.pose(man.animationDuration(0) / 2);
  float moved = 0.0f;
  for (std::size_t i = 0; i < a[0].positions.size(); ++i) {
    moved = std::max(moved, glm::length(a[0].positions[i] - b[0].positions[i]));
  }
  EXPECT_GT(moved, 0.05f) << "the walk moves the skinned mesh";
  EXPECT_EQ(GltfModel::load(root + "/Fox/Fox.glb").pose(1.0)[0].triangles.size(), 576u);
}

TEST(GltfModel, MalformedFilesGiveClearErrors) {
  const auto tmp =
      std::filesystem::temp_directory_path() / ("hsvsim_gltf_bad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  auto file = [&](const std::string& name, const std::string& content) {
    std::string p = (tmp / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  };
  EXPECT_NE(errorOf((tmp / "absent.gltf").string()).find("absent.gltf"), std::string::npos);
  EXPECT_FALSE(
      errorOf(file("truncated.gltf", R"({"asset": {"version": "2.0"}, "nodes": [)")).empty());
  EXPECT_FALSE(errorOf(file("truncated.glb", std::string("glTF\x02\x00\x00\x00", 8))).empty());
  EXPECT_FALSE(errorOf(file("garbage.glb", std::string(200, '\x7f'))).empty());

  Builder out_of_range;
  const int pos = out_of_range.accessor(kQuad, 5126, "VEC3");
  out_of_range.doc["accessors"][pos]["count"] = 1000000;
  out_of_range.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}});
  out_of_range.doc["nodes"].push_back({{"mesh", 0}});
  const std::string e1 = errorOf(out_of_range.write("range"));
  EXPECT_NE(e1.find("past the end"), std::string::npos) << e1;

  Builder bad_index;
  const int p2 = bad_index.accessor(kQuad, 5126, "VEC3");
  bad_index.doc["meshes"].push_back(
      {{"primitives",
        {{{"attributes", {{"POSITION", p2}}},
          {"indices", bad_index.accessor(std::vector<std::uint16_t>{0, 1, 9}, 5123, "SCALAR")}}}}});
  bad_index.doc["nodes"].push_back({{"mesh", 0}});
  const std::string e2 = errorOf(bad_index.write("index"));
  EXPECT_NE(e2.find("index 9 beyond"), std::string::npos) << e2;

  Builder cycle;
  const int p3 = cycle.accessor(kQuad, 5126, "VEC3");
  cycle.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", p3}}}}}}});
  cycle.doc["nodes"].push_back({{"mesh", 0}, {"children", {0}}});
  const std::string e3 = errorOf(cycle.write("cycle"));
  EXPECT_FALSE(e3.empty()) << "a node that is its own child";

  Builder wrong_type;
  const int p4 = wrong_type.accessor(std::vector<float>{0, 0, 0, 1}, 5126, "VEC4");
  wrong_type.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", p4}}}}}}});
  wrong_type.doc["nodes"].push_back({{"mesh", 0}});
  const std::string e4 = errorOf(wrong_type.write("type"));
  EXPECT_NE(e4.find("wrong element type"), std::string::npos) << e4;
}

TEST(GltfModel, AUsersModelWithoutItsTexturesIsWarnedOfOnce) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hsvsim_gltf_" + std::to_string(::getpid()) + "_duck");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char* file : {"Duck.gltf", "Duck0.bin"}) {
    std::filesystem::copy_file(std::string(HSVSIM_MODELS_DIR) + "/Duck/" + file, dir / file);
  }
  const GltfModel duck = GltfModel::load((dir / "Duck.gltf").string());
  ASSERT_EQ(duck.warnings().size(), 1u) << "one warning for the missing texture";
  EXPECT_NE(duck.warnings()[0].find("1 texture file(s) missing"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hsvsim::stimuli
