// Shadow volumes of the checked-in models: closed in the counting sense for point and
// directional lights, whatever holes and non-manifold edges the meshes have; and frames
// built from them render with DB, H and H+DB exactly as with BF.

#include <gtest/gtest.h>

#include "golden/prepared_volume.h"
#include "golden/shadow_renderer.h"
#include "stimuli/frame_builder.h"
#include "stimuli/mesh_shadow_volume.h"

namespace hsvsim::stimuli {
namespace {

const std::string kScenes = HSVSIM_SHARED_SCENES;

const std::vector<std::string>& models() {
  static const std::vector<std::string> m = {"Box/Box.gltf",
                                             "Duck/Duck.gltf",
                                             "Suzanne/Suzanne.gltf",
                                             "TorusKnot/torusknot.gltf",
                                             "TwoSidedPlane/TwoSidedPlane.gltf",
                                             "RiggedFigure/RiggedFigure.gltf",
                                             "CesiumMan/CesiumMan.gltf",
                                             "Fox/Fox.glb",
                                             "StanfordBunny/bunny.glb",
                                             "SponzaLOD4/sponza_s_lod4.glb"};
  return m;
}

// The model scaled and moved into a unit-size box standing on y = 0 around the origin.
PosedMesh normalized(const PosedMesh& m) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : m.positions)
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  const float size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  PosedMesh out = m;
  for (auto& p : out.positions) {
    p = (p - glm::vec3(0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z))) / size;
    p.y += 0.3f;
  }
  return out;
}

PosedMesh floorMesh() {
  PosedMesh f;
  f.name = "floor";
  f.positions = {{-3, 0, -3}, {3, 0, -3}, {3, 0, 3}, {-3, 0, 3}};
  f.triangles = {{0, 2, 1}, {0, 3, 2}};
  return f;
}

class ModelVolume : public testing::TestWithParam<std::string> {};

TEST_P(ModelVolume, IsClosedInTheCountingSense) {
  const GltfModel model = GltfModel::load(kScenes + "/" + GetParam());
  const PosedMesh mesh = normalized(model.pose(0.3)[0]);
  for (const glm::vec4 light :
       {glm::vec4(2.0f, 4.0f, 1.0f, 1.0f), glm::vec4(-0.3f, 1.0f, 0.2f, 0.0f)}) {
    const MeshVolume v = meshShadowVolume(mesh, light, true);
    ASSERT_GT(v.triangles.size(), 0u);
    std::vector<golden::ClipTriangle> tris;
    for (const auto& t : v.triangles)
      tris.push_back({{t[0], t[1], t[2]}});
    std::size_t open = 0;
    for (const auto& e : golden::findOpenEdges(tris))
      open += e[0] + e[1] + e[2];
    EXPECT_EQ(open, 0u) << GetParam() << " light w " << light.w;
  }
}

TEST_P(ModelVolume, FramesRenderExactlyAsBruteForce) {
  const GltfModel model = GltfModel::load(kScenes + "/" + GetParam());
  const std::vector<SceneMesh> scene = {{normalized(model.pose(0.3)[0]), true},
                                        {floorMesh(), false}};
  int frame_no = 0;
  for (const Camera camera : {Camera{{0.0f, 1.5f, 2.5f}, {0.0f, 0.4f, 0.0f}},
                              Camera{{0.05f, 0.45f, 0.05f}, {1.0f, 0.0f, 1.0f}}}) {
    for (const glm::vec4 light :
         {glm::vec4(1.0f, 3.0f, 0.5f, 1.0f), glm::vec4(0.4f, 1.0f, -0.3f, 0.0f)}) {
      const golden::Frame f =
          buildFrame(scene, camera, light, 160, 120, static_cast<std::uint32_t>(frame_no++));
      const golden::FrameContext ctx(f);
      for (std::uint32_t ts : {8u, 16u}) {
        const auto bf = golden::renderShadows(ctx, {golden::Algorithm::BruteForce, ts});
        for (golden::Algorithm a : {golden::Algorithm::DepthBounds, golden::Algorithm::Hierarchical,
                                    golden::Algorithm::HierarchicalBounds}) {
          const auto r = golden::renderShadows(ctx, {a, ts});
          std::size_t differing = 0;
          for (std::size_t p = 0; p < bf.shadow_mask.size(); ++p)
            differing += r.shadow_mask[p] != bf.shadow_mask[p];
          EXPECT_EQ(differing, 0u) << GetParam() << " " << golden::algorithmLabel(a) << " frame "
                                   << frame_no - 1 << " tile " << ts;
        }
        if (frame_no == 1 && ts == 8) {
          EXPECT_GT(bf.counters.shadowed_pixels, 0u) << GetParam();
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(CheckedIn, ModelVolume, testing::ValuesIn(models()),
                         [](const testing::TestParamInfo<std::string>& param) {
                           return param.param.substr(0, param.param.find('/'));
                         });

TEST(MeshShadowVolume, FiniteRangeVolumesAreClosedAndRenderExactly) {
  const GltfModel model = GltfModel::load(kScenes + "/Duck/Duck.gltf");
  const PosedMesh duck = normalized(model.pose()[0]);
  const glm::vec4 light(0.5f, 2.5f, 0.8f, 1.0f);
  const MeshVolume v = meshShadowVolume(duck, light, true, 3.0f);
  std::vector<golden::ClipTriangle> tris;
  for (const auto& t : v.triangles) {
    tris.push_back({{t[0], t[1], t[2]}});
    for (const auto& p : t)
      EXPECT_EQ(p.w, 1.0f) << "extruded to the range, not to infinity";
  }
  std::size_t open = 0;
  for (const auto& e : golden::findOpenEdges(tris))
    open += e[0] + e[1] + e[2];
  EXPECT_EQ(open, 0u);
  const golden::Frame f = buildFrame({{duck, true}, {floorMesh(), false}},
                                     Camera{{0.0f, 1.5f, 2.5f}, {0.0f, 0.4f, 0.0f}}, light, 160,
                                     120, 0, VolumeMethod::ZFail, 3.0f);
  const golden::FrameContext ctx(f);
  const auto bf = golden::renderShadows(ctx, {golden::Algorithm::BruteForce, 8});
  EXPECT_GT(bf.counters.shadowed_pixels, 0u);
  for (golden::Algorithm a : {golden::Algorithm::DepthBounds, golden::Algorithm::Hierarchical}) {
    EXPECT_EQ(golden::renderShadows(ctx, {a, 8}).shadow_mask, bf.shadow_mask)
        << golden::algorithmLabel(a);
  }
}

TEST(MeshShadowVolume, SameMeshSameVolume) {
  const GltfModel model = GltfModel::load(kScenes + "/Suzanne/Suzanne.gltf");
  const PosedMesh m = model.pose()[0];
  const MeshVolume a = meshShadowVolume(m, {1, 3, 2, 1}, true),
                   b = meshShadowVolume(m, {1, 3, 2, 1}, true);
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    ASSERT_EQ(a.triangles[i], b.triangles[i]);
}

TEST(MeshShadowVolume, ClosedBoxHasFourSilhouetteEdgesFromAnOverheadLight) {
  const GltfModel model = GltfModel::load(kScenes + "/Box/Box.gltf");
  // Light straight above: only the top face is lit; its four edges are the silhouette.
  const MeshVolume v = meshShadowVolume(model.pose()[0], {0.0f, 10.0f, 0.0f, 1.0f}, true);
  EXPECT_EQ(v.light_cap, 2u);
  EXPECT_EQ(v.dark_cap, 2u);
  EXPECT_EQ(v.sides, 8u);
}

}  // namespace
}  // namespace hsvsim::stimuli
