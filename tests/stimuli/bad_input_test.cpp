// The bad-input campaign's literal inputs (tests/data/bad_input, README.md there), each
// refused with an InputError naming the file and what is wrong, within bounded time and
// memory: glTF and GLB files tinygltf alone would crash on, over-read or silently accept,
// JSON that names no line, scenes that gave NaN geometry, and values a stream cannot hold.

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "config/input_error.h"
#include "config/input_file.h"
#include "config/json_document.h"
#include "golden/frame.h"
#include "stimuli/gltf_model.h"
#include "stimuli/scene_description.h"
#include "stimuli/stream_error.h"
#include "stimuli/stream_reader.h"
#include "stimuli/stream_writer.h"
#include "stimuli/walkthrough.h"

namespace hsvsim::stimuli {
namespace {

const std::string kDir = HSVSIM_BAD_INPUT_DIR;

// The message of the InputError that `load` throws; a failure if it throws none.
template <typename Fn>
std::string inputErrorOf(Fn&& load) {
  try {
    load();
  } catch (const config::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

std::string modelError(const std::string& name) {
  return inputErrorOf([&] { GltfModel::load(kDir + "/" + name); });
}

// Walkthrough construction loads the models; frame 0 poses and projects everything.
std::string sceneError(const std::string& name) {
  return inputErrorOf([&] { Walkthrough(loadSceneDescription(kDir + "/" + name)).frame(0); });
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

TEST(BadInput, ValidTwinsOfTheBadModelsLoad) {
  EXPECT_EQ(GltfModel::load(kDir + "/triangle.gltf").pose()[0].triangles.size(), 1u);
  EXPECT_EQ(GltfModel::load(kDir + "/triangle.glb").pose()[0].triangles.size(), 1u);
  EXPECT_EQ(
      Walkthrough(loadSceneDescription(kDir + "/scene_triangle.json")).frame(0).volumes.size(), 1u);
}

TEST(BadInput, JsonNested20000DeepIsRefusedBeforeTinygltfRecurses) {
  const std::string e = modelError("extras_nested_20000.gltf");
  EXPECT_CONTAINS(e, "extras_nested_20000.gltf:1:");
  EXPECT_CONTAINS(e, "nested deeper than 256 levels");
}

TEST(BadInput, GlbChunkPastTheEndOfTheFile) {
  const std::string e = modelError("glb_bin_chunk_past_end.glb");
  EXPECT_CONTAINS(e, "glb_bin_chunk_past_end.glb: GLB chunk 1");
  EXPECT_CONTAINS(e, "runs 8 bytes past the end of the file");
}

TEST(BadInput, GlbVersion1) {
  EXPECT_CONTAINS(modelError("glb_version_1.glb"),
                  "glb_version_1.glb: GLB version 1, only version 2 (glTF 2.0) is supported");
}

TEST(BadInput, AccessorCountsBeyondTheBufferFailBeforeAllocating) {
  for (const char* name :
       {"accessor_count_1.5e8.gltf", "accessor_count_4e9.gltf", "accessor_count_u64_max.gltf"}) {
    const std::string e = modelError(name);
    EXPECT_CONTAINS(e, std::string(name) + ": accessor 0: ");
    EXPECT_CONTAINS(e, "elements reach past the end of buffer view 0");
  }
}

TEST(BadInput, NegativeByteOffsetIsAnError) {
  EXPECT_CONTAINS(modelError("accessor_byte_offset_-16.gltf"),
                  "accessors[0].byteOffset: must be a non-negative integer, not -16");
}

TEST(BadInput, ComponentTypeDoubleIsNamed) {
  EXPECT_CONTAINS(modelError("component_type_double.gltf"),
                  "accessors[0].componentType: 5130 is not a glTF 2.0 component type");
}

TEST(BadInput, BufferUriNamingADeviceIsRefused) {
  EXPECT_CONTAINS(modelError("buffer_uri_dev_zero.gltf"),
                  "buffer_uri_dev_zero.gltf: buffers[0].uri '/dev/zero': an absolute path");
  // dev_zero_link.bin is a symbolic link to /dev/zero beside the model.
  const std::string e = modelError("buffer_uri_device_link.gltf");
  EXPECT_CONTAINS(e, "buffers[0].uri 'dev_zero_link.bin': ");
  EXPECT_CONTAINS(e, "dev_zero_link.bin: is a device, not a regular file");
}

TEST(BadInput, NodeScaleBeyondSinglePrecisionIsAnError) {
  EXPECT_CONTAINS(modelError("node_scale_1e39.gltf"),
                  "mesh tri: node 0's transform takes vertex 0 to a non-finite position");
}

TEST(BadInput, GeometryNoStreamCanHoldNamesTheObject) {
  const std::string e = sceneError("scene_model_scale_1e20.json");
  EXPECT_CONTAINS(e, "objects[1] (node_scale_1e20.gltf, mesh tri): frame 0: ");
  EXPECT_CONTAINS(e, "magnitude above 1e18");
}

TEST(BadInput, CameraLookingAlongItsUpVectorIsAnError) {
  EXPECT_CONTAINS(sceneError("scene_camera_looks_down_up.json"),
                  "scene_camera_looks_down_up.json: camera.path[0].up: parallel to the view");
}

TEST(BadInput, SceneModelPathNamingADirectory) {
  EXPECT_CONTAINS(sceneError("scene_model_directory.json"), ": is a directory (objects[1].model)");
}

TEST(BadInput, NumberOutOfDoubleRangeNamesFileAndLine) {
  EXPECT_CONTAINS(sceneError("scene_number_1e400.json"),
                  "scene_number_1e400.json:7:17: not valid JSON: number overflow parsing '1e400'");
}

TEST(BadInput, NulByteInANumberIsNamedNotCutShort) {
  EXPECT_CONTAINS(sceneError("scene_nul_in_number.json"),
                  "scene_nul_in_number.json:7:13: a NUL byte, which JSON text cannot hold");
}

TEST(BadInput, BoxCountAboveTheDocumentedMaximum) {
  EXPECT_CONTAINS(sceneError("scene_boxes_1e6.json"),
                  "objects[1].boxes.count: must be in 1..100000");
}

// Each object within its own limit, the scene above its total: refused before building.
TEST(BadInput, SceneAboveItsTotalBudget) {
  EXPECT_CONTAINS(sceneError("scene_budget_two_boxes_1e5.json"),
                  "objects: procedural objects of 2400002 triangles in all, above the scene's "
                  "limit of 1000000");
  EXPECT_CONTAINS(sceneError("scene_budget_tiers_and_floor.json"),
                  "objects: procedural objects of 3200002 triangles in all");
  // A model's triangles count too, once it is loaded: the Fox (576 triangles) 1800 times.
  nlohmann::json scene = nlohmann::json::parse(R"({"name": "foxes", "resolution": [64, 48],
      "camera": {"path": [{"eye": [0, 1, 3], "target": [0, 0, 0]}]},
      "light": {"path": [{"position": [1, 3, 2]}]}, "objects": []})");
  for (int i = 0; i < 1800; ++i) scene["objects"].push_back({{"model", "Fox/Fox.glb"}});
  const std::string models = std::string(HSVSIM_SOURCE_DIR) + "/stimuli/scenes/models";
  EXPECT_CONTAINS(
      inputErrorOf([&] { Walkthrough w(parseSceneDescription(scene, "foxes", models)); }),
      "foxes: objects[1736]: the scene's objects reach 1000512 triangles, above its "
      "limit of 1000000");
  nlohmann::json many = scene;
  many["objects"] = nlohmann::json::array();
  for (int i = 0; i <= kMaxSceneObjects; ++i)
    many["objects"].push_back({{"floor", {{"cells", 1}}}});
  EXPECT_CONTAINS(inputErrorOf([&] { parseSceneDescription(many, "many", models); }),
                  "objects: 10001 objects, above the limit of 10000");
}

TEST(BadInput, JsonErrorsGiveLineAndColumnAndPrintableText) {
  const std::string e =
      inputErrorOf([] { config::parseJsonDocument("{\n  \"a\": [1,\n  2,\x01]\n}", "doc.json"); });
  EXPECT_CONTAINS(e, "doc.json:3:");
  EXPECT_CONTAINS(e, "<U+0001>");
  EXPECT_EQ(
      config::parseJsonDocument(std::string(256, '[') + std::string(256, ']'), "ok.json").size(),
      1u);
  EXPECT_CONTAINS(inputErrorOf([] {
                    config::parseJsonDocument(std::string(257, '[') + std::string(257, ']'),
                                              "deep.json");
                  }),
                  "deep.json:1:257: JSON nested deeper than 256 levels");
  // Brackets inside strings do not count.
  EXPECT_EQ(config::parseJsonDocument("[\"" + std::string(1000, '[') + "\"]", "s.json").size(), 1u);
}

TEST(BadInput, DuplicateKeysAreRefusedWithTheSecondOnesLine) {
  EXPECT_CONTAINS(inputErrorOf([] {
                    config::parseJsonDocument("{\"a\": {\"b\": 1,\n \"c\": 2, \"b\": 3}}",
                                              "doc.json");
                  }),
                  "doc.json:2:10: key \"b\" appears twice in one object");
  // The same key in two objects is no duplicate.
  EXPECT_NO_THROW(config::parseJsonDocument(R"({"a": {"b": 1}, "c": {"b": 2}})", "doc.json"));
}

TEST(BadInput, OnlyRegularFilesAreRead) {
  EXPECT_CONTAINS(inputErrorOf([] { config::readInputFile("/dev/zero", 1024); }),
                  "/dev/zero: is a device, not a regular file");
  EXPECT_CONTAINS(inputErrorOf([] { config::readInputFile(kDir, 1024); }), ": is a directory");
  EXPECT_CONTAINS(inputErrorOf([] { config::readInputFile(kDir + "/triangle.gltf", 16); }),
                  "above the limit of 16");
  const std::string fifo = std::filesystem::temp_directory_path() /
                           ("hsvsim_bad_input_fifo_" + std::to_string(::getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Refused without waiting for a writer.
  EXPECT_CONTAINS(inputErrorOf([&] { config::readInputFile(fifo, 1024); }), "is a pipe");
  std::filesystem::remove(fifo);
}

TEST(BadInput, StreamReaderRefusesDirectoriesAndEndlessDevicesInBoundedTime) {
  EXPECT_CONTAINS(inputErrorOf([] { readStream(kDir); }), ": is a directory");
  EXPECT_CONTAINS(inputErrorOf([] { readStream("/dev/zero"); }),
                  "/dev/zero:1: line longer than 65536 bytes");
}

TEST(BadInput, StreamWriterRefusesWhatTheReaderRefuses) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("hsvsim_bad_writer_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  golden::Frame f;
  f.index = 3;
  f.width = f.height = 16;
  golden::ShadowVolume v;
  v.id = 7;
  v.triangles.push_back(
      {{glm::vec4(0, 0, 0, 1), glm::vec4(1e20f, 0, 0, 1), glm::vec4(0, 1, 0, 1)}});
  f.volumes.push_back(v);
  for (const char* name : {"huge.hsvs", "huge.hsvb"}) {
    const std::string path = (dir / name).string();
    const std::string e = inputErrorOf([&] { writeStream(path, {f}); });
    EXPECT_CONTAINS(e, path + ": frame 3 volume 7 triangle 0: value 1e+20 cannot be stored");
    EXPECT_FALSE(std::filesystem::exists(path)) << name;
    EXPECT_FALSE(std::filesystem::exists(path + ".partial")) << name;
  }
  f.volumes[0].triangles[0].v[1].x = NAN;
  EXPECT_CONTAINS(inputErrorOf([&] { writeStream((dir / "nan.hsvs").string(), {f}); }),
                  "cannot be stored (NaN, infinite");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hsvsim::stimuli
