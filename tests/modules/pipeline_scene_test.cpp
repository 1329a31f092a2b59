// The whole pipeline bit-exact against the golden model on the first frame of every
// checked-in scene, at 320x256 (CI time), for all four algorithms, at tile sizes 8 and 16:
// stencil buffer, shadow mask and every counter. The protocol checker is on, except for
// the largest scenes approximately timed, where it would cost four times the run (about
// 200 s each); the other scenes check every binding in that mode. The largest scenes take
// one tile size a mode (8 loosely, 16 approximately timed; 20 to 40 s a run): the smaller
// scenes cover both sizes in both modes.

#include <gtest/gtest.h>

#include "stimuli/walkthrough.h"
#include "support/pipeline_check.h"
#include "support/test_name.h"

namespace hsvsim::testbench {
namespace {

struct SceneCase {
  std::string scene;
  std::uint32_t tile_size;
};

void PrintTo(const SceneCase& c, std::ostream* os) {
  *os << c.scene << " at tile size " << c.tile_size;
}

// The largest built-in scenes: sponza and both powerplants.
bool largest(const std::string& scene) {
  return scene == "sponza" || scene.find("powerplant") != std::string::npos;
}

class PipelineScene : public testing::TestWithParam<SceneCase> {};

TEST_P(PipelineScene, AllAlgorithmsMatchGolden) {
  stimuli::SceneDescription s = stimuli::resolveScene(GetParam().scene);
  s.width = 320;
  s.height = 256;
  const stimuli::Walkthrough walk(s);
  const std::vector<golden::Frame> frames{walk.frame(0)};
  config::PipelineConfig config;
  config.frame.tile_size = GetParam().tile_size;
  const bool checks = !(largest(GetParam().scene) && std::string(test::testTimingMode()) == "at");
  const TlmRun run = test::runAndCheckAgainstGolden(
      frames, config, true, true, {golden::kAllAlgorithms.begin(), golden::kAllAlgorithms.end()},
      checks);
  ASSERT_TRUE(run.completed) << run.failure;
}

std::vector<SceneCase> cases() {
  const std::uint32_t largest_tile = std::string(test::testTimingMode()) == "at" ? 16 : 8;
  std::vector<SceneCase> c;
  for (const std::string& name : stimuli::builtInSceneNames()) {
    for (std::uint32_t ts : {8u, 16u}) {
      if (!largest(name) || ts == largest_tile) c.push_back({name, ts});
    }
  }
  return c;
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, PipelineScene, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<SceneCase>& param) {
                           return test::testNameOf(param.param.scene) + "_tile" +
                                  std::to_string(param.param.tile_size);
                         });

}  // namespace
}  // namespace hsvsim::testbench
