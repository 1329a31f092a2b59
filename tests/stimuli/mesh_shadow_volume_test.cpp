// Shadow volumes of the checked-in models: closed in the counting sense for point and
// directional lights, whatever holes and non-manifold edges the meshes have; and frames
// built from them render with DB, H and H+DB exactly as with BF.

#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "golden/prepared_volume.h"
#include "golden/shadow_renderer.h"
#include "stimuli/frame_builder.h"
#include "stimuli/mesh_shadow_volume.h"

namespace hsvsim::stimuli {
namespace {

const std::string kScenes = HSVSIM_MODELS_DIR;

const std::vector<std::string>& models() {
  static const std::vector<std::string> m = {"Box/Box.gltf",
                                             "Duck/Duck.gltf",
                                             "Suzanne/Suzanne.gltf",
                                             "TorusKnot/torusknot.gltf",
                                             "TwoSidedPlane/TwoSidedPlane.gltf",
                                             "Triangle/Triangle.gltf",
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
  for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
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
    for (const auto& t : v.triangles) tris.push_back({{t[0], t[1], t[2]}});
    std::size_t open = 0;
    for (const auto& e : golden::findOpenEdges(tris)) open += e[0] + e[1] + e[2];
    EXPECT_EQ(open, 0u) << GetParam() << " light w " << light.w;
  }
}

// Signed crossings of the ray o + t d (t > 0) with the triangles: +1 where the ray leaves
// through a triangle (along its normal), -1 where it enters. Double precision throughout.
int netCrossings(const std::vector<std::array<glm::dvec3, 3>>& tris, const glm::dvec3& o,
                 const glm::dvec3& d, double t_max) {
  int net = 0;
  for (const auto& tri : tris) {
    const glm::dvec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0) continue;
    const glm::dvec3 s = o - tri[0];
    const double u = glm::dot(s, p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, q) / det;
    if (t <= 0.0 || t >= t_max) continue;
    net += glm::dot(glm::cross(e1, e2), d) > 0.0 ? 1 : -1;
  }
  return net;
}

TEST_P(ModelVolume, RandomRaysCountWhatThePointInVolumeTestSays) {
  const GltfModel model = GltfModel::load(kScenes + "/" + GetParam());
  const PosedMesh mesh = normalized(model.pose(0.3)[0]);
  const glm::dvec3 light(1.5, 3.0, 0.7);
  // A finite range far beyond the test points keeps every triangle finite.
  const MeshVolume v = meshShadowVolume(mesh, glm::vec4(glm::vec3(light), 1.0f), true, 200.0f);
  std::vector<std::array<glm::dvec3, 3>> volume, occluders;
  for (const auto& t : v.triangles) {
    volume.push_back({glm::dvec3(t[0]) / double(t[0].w), glm::dvec3(t[1]) / double(t[1].w),
                      glm::dvec3(t[2]) / double(t[2].w)});
  }
  // The light cap is the set of occluding triangles, turned towards the light.
  occluders.assign(volume.begin(), volume.begin() + static_cast<std::ptrdiff_t>(v.light_cap));
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> box(-1.2, 1.2), unit(-1.0, 1.0);
  int inside = 0;
  for (int i = 0; i < 300; ++i) {
    const glm::dvec3 point(box(rng), 0.6 * box(rng) + 0.5, box(rng));
    glm::dvec3 dir(unit(rng), unit(rng), unit(rng));
    dir = glm::normalize(dir);
    // Point in volume: how many occluders the segment to the light crosses (the number of
    // prisms holding the point).
    const glm::dvec3 to_light = light - point;
    int expected = 0;
    for (const auto& tri : occluders) {
      expected += std::abs(netCrossings({tri}, point, to_light, 1.0));
    }
    inside += expected > 0;
    ASSERT_EQ(netCrossings(volume, point, dir, 1e30), expected)
        << GetParam() << " point " << i << " (" << point.x << ", " << point.y << ", " << point.z
        << ")";
  }
  EXPECT_GT(inside, 0) << "some points must lie in the shadow";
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
    for (const auto& p : t) EXPECT_EQ(p.w, 1.0f) << "extruded to the range, not to infinity";
  }
  std::size_t open = 0;
  for (const auto& e : golden::findOpenEdges(tris)) open += e[0] + e[1] + e[2];
  EXPECT_EQ(open, 0u);
  const golden::Frame f = buildFrame({{duck, true}, {floorMesh(), false}},
                                     Camera{{0.0f, 1.5f, 2.5f}, {0.0f, 0.4f, 0.0f}}, light, 160,
                                     120, 0, {VolumeMethod::ZFail, 3.0f, {}});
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
  for (std::size_t i = 0; i < a.triangles.size(); ++i) ASSERT_EQ(a.triangles[i], b.triangles[i]);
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
