// The `boxes` object: its footprint range (`width`) and its grouping of boxes into casters
// (`group`), which keeps the boxes and changes only which volume each belongs to.

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "stimuli/walkthrough.h"

namespace hsvsim::stimuli {
namespace {

// A boxes object seen from above and aside, with `boxes` merged into its parameters.
SceneDescription boxesScene(const nlohmann::json& boxes = nlohmann::json::object()) {
  nlohmann::json params = {{"count", 80}, {"seed", 9}, {"area", 12}, {"height", {0.3, 3.0}}};
  params.update(boxes);
  const nlohmann::json j = {
      {"resolution", {160, 128}},
      {"frames", 1},
      {"camera", {{"path", {{{"eye", {-9, 10, 12}}, {"target", {0, 0, 0}}}}}}},
      {"light", {{"path", {{{"position", {-6, 14, -4}}}}}, {"range", 60}}},
      {"objects", {{{"floor", {{"size", 20}}}, {"casts", false}}, {{"boxes", params}}}}};
  return parseSceneDescription(j, "boxes.json", ".");
}

// The meshes of the boxes object (the floor is the first mesh).
std::vector<PosedMesh> boxMeshes(const SceneDescription& s) {
  std::vector<PosedMesh> out;
  for (SceneMesh& m : Walkthrough(s).meshes(0)) {
    if (m.casts) out.push_back(std::move(m.mesh));
  }
  return out;
}

// Every box's eight corners, in a canonical order, whatever mesh holds them.
std::vector<std::vector<float>> boxCorners(const std::vector<PosedMesh>& meshes) {
  std::vector<std::vector<float>> boxes;
  for (const PosedMesh& m : meshes) {
    for (std::size_t b = 0; b < m.positions.size(); b += 8) {
      std::vector<float> corners;
      for (std::size_t k = b; k < b + 8; ++k) {
        corners.insert(corners.end(), {m.positions[k].x, m.positions[k].y, m.positions[k].z});
      }
      boxes.push_back(std::move(corners));
    }
  }
  std::sort(boxes.begin(), boxes.end());
  return boxes;
}

TEST(BoxesObject, EachBoxCastsItsOwnVolumeByDefault) {
  const auto meshes = boxMeshes(boxesScene());
  ASSERT_EQ(meshes.size(), 80u);
  for (const PosedMesh& m : meshes) {
    EXPECT_EQ(m.triangles.size(), 12u);
    const float w = m.positions[7].x - m.positions[0].x, d = m.positions[7].z - m.positions[0].z;
    EXPECT_GE(w, 0.1f);
    EXPECT_LE(w, 0.6f);
    EXPECT_GE(d, 0.1f);
    EXPECT_LE(d, 0.6f);
  }
}

TEST(BoxesObject, WidthBoundsEachSideOfTheFootprint) {
  const auto meshes = boxMeshes(boxesScene({{"width", {0.02, 3.0}}}));
  ASSERT_EQ(meshes.size(), 80u);
  float narrowest = 1e9f, widest = 0.0f;
  for (const PosedMesh& m : meshes) {
    for (const float side :
         {m.positions[7].x - m.positions[0].x, m.positions[7].z - m.positions[0].z}) {
      EXPECT_GE(side, 0.02f * 0.999f);
      EXPECT_LE(side, 3.0f * 1.001f);
      narrowest = std::min(narrowest, side), widest = std::max(widest, side);
    }
  }
  // 160 draws from [0.02, 3] reach outside the default [0.1, 0.6] on both sides.
  EXPECT_LT(narrowest, 0.1f);
  EXPECT_GT(widest, 0.6f);
}

TEST(BoxesObject, GroupKeepsTheBoxesAndJoinsThemIntoOneCasterPerCell) {
  const auto single = boxMeshes(boxesScene());
  const auto grouped = boxMeshes(boxesScene({{"group", 3}}));
  ASSERT_GE(grouped.size(), 2u);
  ASSERT_LE(grouped.size(), 9u);
  std::size_t triangles = 0;
  for (const PosedMesh& m : grouped) triangles += m.triangles.size();
  EXPECT_EQ(triangles, 80u * 12u);
  EXPECT_EQ(boxCorners(grouped), boxCorners(single));
  // A cell's boxes have their lower corner in one third of the area along x and z.
  for (const PosedMesh& m : grouped) {
    float lo_x = 1e9f, hi_x = -1e9f;
    for (std::size_t b = 0; b < m.positions.size(); b += 8) {
      lo_x = std::min(lo_x, m.positions[b].x), hi_x = std::max(hi_x, m.positions[b].x);
    }
    EXPECT_LE(hi_x - lo_x, 12.0f / 3.0f) << m.name;
  }
  EXPECT_EQ(boxMeshes(boxesScene({{"group", 1}})).size(), 1u);
}

// Boxes overlap at random; grouped, one volume holds several overlapping closed boxes, which
// the hierarchy must still resolve exactly.
TEST(BoxesObject, GroupedBoxesRenderWithEveryAlgorithmAsWithBruteForce) {
  for (const int group : {1, 4}) {
    const Walkthrough walk(boxesScene({{"group", group}, {"count", 200}, {"width", {0.05, 2.0}}}));
    const golden::Frame f = walk.frame(0);
    const golden::FrameContext ctx(f);
    const auto bf = golden::renderShadows(ctx, {golden::Algorithm::BruteForce, 8});
    ASSERT_GT(std::count(bf.shadow_mask.begin(), bf.shadow_mask.end(), 1), 0);
    for (golden::Algorithm alg : {golden::Algorithm::DepthBounds, golden::Algorithm::Hierarchical,
                                  golden::Algorithm::HierarchicalBounds}) {
      EXPECT_EQ(golden::renderShadows(ctx, {alg, 8}).shadow_mask, bf.shadow_mask)
          << "group " << group << " " << golden::algorithmLabel(alg);
    }
  }
}

TEST(BoxesObject, BadWidthAndGroupNameTheKey) {
  auto error = [](const nlohmann::json& boxes) {
    try {
      boxesScene(boxes);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"width", {2.0, 1.0}}}), "boxes.json: objects[1].boxes.width: max below min");
  EXPECT_EQ(error({{"width", 0.5}}), "boxes.json: objects[1].boxes.width: expected [min, max]");
  EXPECT_EQ(error({{"width", {0.0, 1.0}}}),
            "boxes.json: objects[1].boxes.width: must be in [0.001000, 10000.000000]");
  EXPECT_EQ(error({{"group", 257}}), "boxes.json: objects[1].boxes.group: must be in 0..256");
  EXPECT_EQ(error({{"group", -1}}), "boxes.json: objects[1].boxes.group: must be in 0..256");
}

}  // namespace
}  // namespace hsvsim::stimuli
