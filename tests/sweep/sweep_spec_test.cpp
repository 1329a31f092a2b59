// Sweep specifications: the product of scenes and axes in a fixed order, zipped keys
// stepping together, and errors that name the spec and the key.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sweep/sweep_spec.h"

namespace hsvsim::sweep {
namespace {

std::string writeSpec(const std::string& name, const std::string& text) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("hsvsim_spec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(SweepSpec, ExpandsScenesTimesAxesLastAxisFastest) {
  const SweepSpec s = loadSweepSpec(writeSpec("product.json", R"({
    "scenes": [{"scene": "simple", "frames": "0..1", "resolution": "64x48"}, "knights"],
    "algorithms": ["h", "bf"],
    "set": {"pipeline.clock_mhz": 500},
    "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 4096]},
             {"zip": [{"key": "frames", "values": ["0", "2..3"]},
                      {"key": "cache.psv.ways", "values": [1, 8]}]}]})"));
  ASSERT_EQ(s.points.size(), 8u);
  EXPECT_EQ(s.axis_keys, (std::vector<std::string>{"scene", "cache.psv.size_bytes", "frames",
                                                   "cache.psv.ways"}));
  const SweepPoint& p = s.points[3];
  EXPECT_EQ(p.index, 3u);
  EXPECT_EQ(p.input.scene, "simple");
  EXPECT_EQ(p.input.width, 64u);
  EXPECT_EQ(p.input.frames.first, 2u);
  EXPECT_EQ(p.input.frames.last, 3u);
  EXPECT_EQ(p.config_document["cache"]["psv"]["size_bytes"], 4096);
  EXPECT_EQ(p.config_document["cache"]["psv"]["ways"], 8);
  EXPECT_EQ(p.config_document["pipeline"]["clock_mhz"], 500);
  EXPECT_EQ(p.algorithms, (std::vector<golden::Algorithm>{golden::Algorithm::Hierarchical,
                                                          golden::Algorithm::BruteForce}));
  const SweepPoint& q = s.points[4];
  EXPECT_EQ(q.input.scene, "knights");
  EXPECT_TRUE(q.input.has_frames);  // the frames axis applies to every scene
  EXPECT_EQ(q.input.frames.last, 0u);
  EXPECT_EQ(q.input.width, 0u);  // the scene's own resolution
  EXPECT_EQ(q.axis_values.front().second, "knights");
}

TEST(SweepSpec, AlgorithmAxisRunsOneAlgorithmPerPoint) {
  const SweepSpec s = loadSweepSpec(writeSpec("algorithm.json", R"({
    "scenes": ["simple"], "axes": [{"key": "algorithm", "values": ["bf", "hdb"]}]})"));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].algorithms,
            (std::vector<golden::Algorithm>{golden::Algorithm::HierarchicalBounds}));
}

TEST(SweepSpec, OrderAxesSetTheScenesSubmissionOrder) {
  const SweepSpec s = loadSweepSpec(writeSpec("order.json", R"({
    "scenes": ["simple"],
    "axes": [{"key": "volume_order", "values": ["as_built", "random"]},
             {"key": "triangle_order", "values": ["morton"]}]})"));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0].input.volume_order, stimuli::VolumeOrder::AsBuilt);
  EXPECT_EQ(s.points[1].input.volume_order, stimuli::VolumeOrder::Random);
  EXPECT_EQ(s.points[1].input.triangle_order, stimuli::TriangleOrder::Morton);
  const SweepSpec plain = loadSweepSpec(writeSpec("plain.json", R"({"scenes": ["simple"]})"));
  EXPECT_FALSE(plain.points[0].input.volume_order) << "no axis: the scene's own order";
}

TEST(SweepSpec, ErrorsNameTheSpecAndTheKey) {
  const struct {
    const char* spec;
    const char* message;
  } cases[] = {
      {R"({"scenes": ["simple"], "axis": []})", "axis: unknown key"},
      {R"({"axes": []})", "scenes: expected a non-empty array of scenes"},
      {R"({"scenes": [{"frames": "0"}]})", "scenes[0]: needs scene"},
      {R"({"scenes": [{"scene": "simple", "frames": "3..1"}]})",
       "scenes[0].frames: expected frames as \"A..B\""},
      {R"({"scenes": ["simple"], "axes": [{"key": "resolution", "values": ["64"]}]})",
       "axes[0].values[0]: expected a resolution as \"WxH\", each in 1..16384"},
      {R"({"scenes": ["simple"], "axes": [{"key": "scene", "values": ["knights"]}]})",
       "axes[0].key: scenes are the spec's scenes list"},
      {R"({"scenes": ["simple"], "axes": [{"key": "z.compression", "values": []}]})",
       "axes[0].values: expected a non-empty array"},
      {R"({"scenes": ["simple"], "axes": [{"zip": [{"key": "a.b", "values": [1, 2]},
          {"key": "c.d", "values": [1]}]}]})",
       "axes[0].zip[1].values: has 1 values where the zip's first key has 2"},
      {R"({"scenes": ["simple"], "axes": [{"key": "a.b", "values": [1]},
          {"key": "a.b", "values": [2]}]})",
       "axes: key a.b is an axis twice"},
      {R"({"scenes": ["simple"], "algorithms": ["h"],
          "axes": [{"key": "algorithm", "values": ["bf"]}]})",
       "algorithms: excludes an algorithm axis"},
      {R"({"scenes": ["simple"], "algorithms": ["h", "x"]})",
       "algorithms[1]: expected one of bf, db, h, hdb"},
      {R"({"scenes": ["simple"], "config": "missing.json"})", "config: "},
      {R"({"scenes": ["simple"], "axes": [{"key": "volume_order", "values": ["nearest"]}]})",
       "axes[0].values[0]: expected \"as_built\", \"front_to_back\""},
      {R"({"scenes": ["simple"], "axes": [{"key": "triangle_order", "values": [1]}]})",
       "axes[0].values[0]: expected \"as_built\", \"silhouette_loop\" or \"morton\""},
  };
  for (const auto& c : cases) {
    const std::string path = writeSpec("bad.json", c.spec);
    try {
      loadSweepSpec(path);
      ADD_FAILURE() << "no error for " << c.spec;
    } catch (const SweepSpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": " + c.message, 0), 0u)
          << e.what() << "\nexpected: " << c.message;
    }
  }
}

TEST(SweepSpec, MalformedJsonNamesLineAndColumn) {
  const std::string path = writeSpec("syntax.json", "{\n  \"scenes\": [\n}");
  try {
    loadSweepSpec(path);
    FAIL() << "no error";
  } catch (const SweepSpecError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace hsvsim::sweep
