// Submission order (shadows.volume_order, shadows.triangle_order): every order of volumes and
// of the triangles inside them gives the same shadow mask (stencil operations commute) with
// BF and with H, and each order is what it names: front to back by caster distance, largest
// first by clipped screen area, random reproducible from its seed, silhouette loops chained
// edge to edge, Morton by screen position.

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "stimuli/box_mesh.h"
#include "stimuli/mesh_shadow_volume.h"
#include "stimuli/scene_description.h"
#include "stimuli/shadow_volume_builder.h"
#include "stimuli/submission_order.h"
#include "stimuli/walkthrough.h"

namespace hsvsim::stimuli {
namespace {

constexpr VolumeOrder kVolumeOrders[] = {VolumeOrder::AsBuilt, VolumeOrder::FrontToBack,
                                         VolumeOrder::BackToFront, VolumeOrder::LargestFirst,
                                         VolumeOrder::Random};
constexpr TriangleOrder kTriangleOrders[] = {TriangleOrder::AsBuilt, TriangleOrder::SilhouetteLoop,
                                             TriangleOrder::Morton};

constexpr std::uint32_t kWidth = 192, kHeight = 144;

// Sixty random boxes on a floor, each its own volume, seen from above and aside.
SceneDescription boxes() {
  const nlohmann::json j = {
      {"camera",
       {{"fovy_degrees", 60},
        {"path", {{{"time", 0}, {"eye", {-9, 6, 9}}, {"target", {0, 0.5, 0}}}}}}},
      {"light", {{"path", {{{"time", 0}, {"position", {-4, 12, -2}}}}}}},
      {"shadows", {{"method", "zfail"}}},
      {"objects",
       {{{"floor", {{"size", 30}}}, {"casts", false}},
        {{"boxes", {{"count", 60}, {"seed", 5}, {"area", 12}, {"height", {0.3, 3.0}}}}}}}};
  return parseSceneDescription(j, "boxes", ".");
}

SceneDescription scene(const std::string& name) {
  return name == "boxes" ? boxes() : resolveScene(name);
}

// Frame 1 of a scene at a reduced resolution, built in the given order; the scene's models
// are loaded and posed once.
class OrderedFrames {
 public:
  explicit OrderedFrames(const std::string& name)
      : walk_(reduced(scene(name))), meshes_(walk_.meshes(1)) {}
  golden::Frame frame(VolumeOrder volumes, TriangleOrder triangles, std::uint32_t seed = 1) const {
    ShadowOptions shadows{
        walk_.scene().method, walk_.scene().light_range, {volumes, triangles, seed}};
    return buildFrame(meshes_, walk_.camera(1), walk_.light(1), kWidth, kHeight, 1, shadows);
  }

 private:
  static SceneDescription reduced(SceneDescription s) {
    s.width = kWidth;
    s.height = kHeight;
    s.frames = 2;
    return s;
  }
  Walkthrough walk_;
  std::vector<SceneMesh> meshes_;
};

// Each volume's triangles as a sorted multiset, in volume order: what an order may permute.
std::vector<std::vector<std::array<float, 12>>> volumeContents(const golden::Frame& f) {
  std::vector<std::vector<std::array<float, 12>>> out;
  for (const golden::ShadowVolume& v : f.volumes) {
    std::vector<std::array<float, 12>> tris;
    for (const golden::ClipTriangle& t : v.triangles) {
      std::array<float, 12> a{};
      auto cursor = a.begin();
      for (const glm::vec4& vertex : t.v) cursor = std::copy(&vertex[0], &vertex[0] + 4, cursor);
      tris.push_back(a);
    }
    std::sort(tris.begin(), tris.end());
    out.push_back(std::move(tris));
  }
  return out;
}

class EveryOrder : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryOrder, GivesTheSameShadowMaskWithBfAndH) {
  const OrderedFrames frames(GetParam());
  const golden::Frame built = frames.frame(VolumeOrder::AsBuilt, TriangleOrder::AsBuilt);
  const auto reference =
      golden::renderShadows(golden::FrameContext(built), {golden::Algorithm::BruteForce, 8});
  ASSERT_GT(reference.counters.shadowed_pixels, 0u);
  auto contents = volumeContents(built);
  std::sort(contents.begin(), contents.end());
  for (VolumeOrder vo : kVolumeOrders) {
    for (TriangleOrder to : kTriangleOrders) {
      const golden::Frame f = frames.frame(vo, to);
      const std::string name = std::string(volumeOrderName(vo)) + " / " + triangleOrderName(to);
      auto reordered = volumeContents(f);
      std::sort(reordered.begin(), reordered.end());
      EXPECT_EQ(reordered, contents) << name << ": not a reordering of the same volumes";
      for (std::size_t i = 0; i < f.volumes.size(); ++i) EXPECT_EQ(f.volumes[i].id, i) << name;
      const golden::FrameContext ctx(f);
      for (golden::Algorithm a : {golden::Algorithm::BruteForce, golden::Algorithm::Hierarchical}) {
        EXPECT_EQ(golden::renderShadows(ctx, {a, 8}).shadow_mask, reference.shadow_mask)
            << name << ", " << golden::algorithmKey(a);
      }
    }
  }
}

// A scene with many volumes (boxes), tiered seating and figures (amphitheater), a few skinned
// figures (knights).
INSTANTIATE_TEST_SUITE_P(Scenes, EveryOrder, ::testing::Values("knights", "boxes", "amphitheater"));

std::vector<std::size_t> triangleCounts(const golden::Frame& f) {
  std::vector<std::size_t> n;
  for (const auto& v : f.volumes) n.push_back(v.triangles.size());
  return n;
}

TEST(VolumeOrder, BackToFrontIsFrontToBackReversedAndLargestFirstIsByArea) {
  const OrderedFrames boxes_frames("boxes");
  const golden::Frame front = boxes_frames.frame(VolumeOrder::FrontToBack, TriangleOrder::AsBuilt);
  const golden::Frame back = boxes_frames.frame(VolumeOrder::BackToFront, TriangleOrder::AsBuilt);
  const golden::Frame built = boxes_frames.frame(VolumeOrder::AsBuilt, TriangleOrder::AsBuilt);
  ASSERT_GT(front.volumes.size(), 10u);
  std::vector<std::size_t> reversed = triangleCounts(back);
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_NE(volumeContents(front), volumeContents(built))
      << "front to back must reorder this scene";
  EXPECT_EQ(triangleCounts(front), reversed);
  const golden::Frame largest =
      boxes_frames.frame(VolumeOrder::LargestFirst, TriangleOrder::AsBuilt);
  for (std::size_t i = 1; i < largest.volumes.size(); ++i) {
    EXPECT_GE(clippedScreenArea(largest.volumes[i - 1].triangles, kWidth, kHeight),
              clippedScreenArea(largest.volumes[i].triangles, kWidth, kHeight))
        << "volume " << i;
  }
}

TEST(VolumeOrder, RandomIsReproducibleFromItsSeedAndChangesWithIt) {
  const OrderedFrames boxes_frames("boxes");
  const auto a = volumeContents(boxes_frames.frame(VolumeOrder::Random, TriangleOrder::AsBuilt));
  const auto b = volumeContents(boxes_frames.frame(VolumeOrder::Random, TriangleOrder::AsBuilt));
  const auto c = volumeContents(boxes_frames.frame(VolumeOrder::Random, TriangleOrder::AsBuilt, 2));
  const auto built =
      volumeContents(boxes_frames.frame(VolumeOrder::AsBuilt, TriangleOrder::AsBuilt));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, built);
}

TEST(TriangleOrder, MortonSortsByScreenPosition) {
  // Three triangles, centroids at NDC x = 0.5, -0.5 and 0 on y = -0.5, and one behind the eye.
  auto at = [](float x, float w) {
    return golden::ClipTriangle{{glm::vec4(x - 0.1f, -0.6f, 0.0f, w),
                                 glm::vec4(x + 0.1f, -0.6f, 0.0f, w),
                                 glm::vec4(x, -0.3f, 0.0f, w)}};
  };
  std::vector<golden::ClipTriangle> tris = {at(-0.5f, -1.0f), at(0.5f, 1.0f), at(-0.5f, 1.0f),
                                            at(0.0f, 1.0f)};
  sortByScreenMorton(tris);
  EXPECT_FLOAT_EQ(tris[0].v[2].x, -0.5f);
  EXPECT_FLOAT_EQ(tris[0].v[2].w, 1.0f);
  EXPECT_FLOAT_EQ(tris[1].v[2].x, 0.0f);
  EXPECT_FLOAT_EQ(tris[2].v[2].x, 0.5f);
  EXPECT_FLOAT_EQ(tris[3].v[2].w, -1.0f) << "behind the eye goes last";
}

TEST(TriangleOrder, SilhouetteLoopChainsEachSideQuadToTheNext) {
  // Two boxes lit from above and aside: two silhouette loops, hexagons of six edges.
  PosedMesh boxes;
  appendBox(boxes, glm::vec3(0.0f), glm::vec3(1.0f));
  appendBox(boxes, glm::vec3(3.0f, 0.0f, 0.0f), glm::vec3(4.0f, 1.0f, 1.0f));
  const glm::vec4 light(0.3f, 1.0f, 0.2f, 0.0f);
  const MeshVolume loops = meshShadowVolume(boxes, light, false, 0.0f, SideOrder::SilhouetteLoop);
  const MeshVolume by_edge = meshShadowVolume(boxes, light, false, 0.0f, SideOrder::ByEdge);
  ASSERT_EQ(loops.sides, 12u);  // directional: one triangle per side edge
  // Side triangle of edge p->q is (Q, P, P'): the next edge starts where this one ended.
  std::size_t chained = 0;
  for (std::size_t i = 1; i < loops.triangles.size(); ++i) {
    chained += loops.triangles[i][1] == loops.triangles[i - 1][0] ? 1 : 0;
  }
  EXPECT_EQ(chained, 10u) << "five links inside each of the two loops";
  std::size_t chained_by_edge = 0;
  for (std::size_t i = 1; i < by_edge.triangles.size(); ++i) {
    chained_by_edge += by_edge.triangles[i][1] == by_edge.triangles[i - 1][0] ? 1 : 0;
  }
  EXPECT_LT(chained_by_edge, chained);
}

TEST(SubmissionOrderScene, BadOrdersNameTheKey) {
  const auto error = [](const nlohmann::json& shadows) {
    nlohmann::json j = {
        {"camera", {{"path", {{{"time", 0}, {"eye", {0, 2, 5}}, {"target", {0, 0, 0}}}}}}},
        {"light", {{"path", {{{"time", 0}, {"position", {1, 5, 1}}}}}}},
        {"shadows", shadows},
        {"objects", {{{"floor", nlohmann::json::object()}}}}};
    try {
      parseSceneDescription(j, "scene.json", ".");
    } catch (const config::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({{"volume_order", "nearest"}}).find("scene.json: shadows.volume_order: expected"),
            std::string::npos);
  EXPECT_NE(error({{"triangle_order", 3}}).find("scene.json: shadows.triangle_order:"),
            std::string::npos);
  EXPECT_NE(error({{"order_seed", -1}}).find("scene.json: shadows.order_seed:"), std::string::npos);
  EXPECT_EQ(error({{"volume_order", "random"}, {"triangle_order", "morton"}, {"order_seed", 7}}),
            "");
}

}  // namespace
}  // namespace hsvsim::stimuli
