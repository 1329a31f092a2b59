// The scenes calibrated to the paper's (docs/validation.md): their shadow-volume triangles
// and BF's processed pixels per frame, averaged over the walkthrough at 1280x1024, lie within
// 25% of Section 6 and Table 1, and their light is set up as Section 6 says (one light,
// moving in Simple, Knights and Powerplant; extruded to the attenuation range in all but
// Amphitheater, which extrudes to infinity; Z-fail in Simple, Knights and Powerplant).

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "stimuli/walkthrough.h"
#include "support/test_name.h"

namespace hsvsim::stimuli {
namespace {

struct PaperScene {
  std::string name;
  double sv_triangles;  // per frame, Section 6
  double bf_pixels;     // per frame, Table 1 "#Pixels in shadow pass", BF
  bool moving_light;
  bool to_infinity;
  bool zfail;
};

void PrintTo(const PaperScene& s, std::ostream* os) {
  *os << s.name;
}

class PaperSceneStatistics : public testing::TestWithParam<PaperScene> {};

TEST_P(PaperSceneStatistics, TrianglesAndBruteForcePixelsAreThePapersWithin25Percent) {
  const PaperScene& paper = GetParam();
  const SceneDescription scene = resolveScene(paper.name);
  EXPECT_EQ(scene.width, 1280u);
  EXPECT_EQ(scene.height, 1024u);
  EXPECT_FALSE(scene.directional_light);
  ASSERT_FALSE(scene.light_path.empty());
  bool moves = false;
  for (const LightKey& k : scene.light_path) moves |= k.value != scene.light_path[0].value;
  EXPECT_EQ(moves, paper.moving_light);
  EXPECT_EQ(scene.light_range == 0.0f, paper.to_infinity);
  EXPECT_EQ(scene.method == VolumeMethod::ZFail, paper.zfail);

  const Walkthrough walk(scene);
  ASSERT_EQ(walk.frameCount(), 8u);
  double triangles = 0, pixels = 0;
  for (std::uint32_t index = 0; index < walk.frameCount(); ++index) {
    const golden::Frame frame = walk.frame(index);
    const golden::FrameContext ctx(frame);
    const golden::FrameResult bf = golden::renderShadows(ctx, {golden::Algorithm::BruteForce, 8});
    triangles += static_cast<double>(bf.counters.sv_triangles);
    pixels += static_cast<double>(bf.counters.shadow_pixels_processed);
  }
  triangles /= walk.frameCount();
  pixels /= walk.frameCount();
  std::printf("%s: %.0f shadow-volume triangles (paper %.0f), %.3f M BF pixels (paper %.3f M)\n",
              paper.name.c_str(), triangles, paper.sv_triangles, pixels / 1e6,
              paper.bf_pixels / 1e6);
  EXPECT_NEAR(triangles, paper.sv_triangles, 0.25 * paper.sv_triangles);
  EXPECT_NEAR(pixels, paper.bf_pixels, 0.25 * paper.bf_pixels);
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperSceneStatistics,
    testing::Values(PaperScene{"paper-simple", 8, 0.28e6, true, false, true},
                    PaperScene{"paper-knights", 18e3, 25.67e6, true, false, true},
                    PaperScene{"paper-amphitheater", 6.6e3, 5.03e6, false, true, false},
                    PaperScene{"paper-powerplant", 572e3, 2269e6, true, false, true}),
    [](const testing::TestParamInfo<PaperScene>& p) { return test::testNameOf(p.param.name); });

}  // namespace
}  // namespace hsvsim::stimuli
