// Every checked-in scene: its frames generate deterministically, its volumes render with
// DB, H and H+DB exactly as with BF, and the BF shadow mask agrees with an independent
// ray-cast shadow test (reduced resolution; docs/stimuli.md records the agreement).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "golden/depth_bounds_precondition.h"
#include "golden/prepared_volume.h"
#include "golden/shadow_renderer.h"
#include "stimuli/stream_writer.h"
#include "stimuli/walkthrough.h"
#include "support/ray_caster.h"
#include "support/test_name.h"

namespace hsvsim::stimuli {
namespace {

constexpr std::uint32_t kWidth = 320, kHeight = 256;

SceneDescription reduced(const std::string& name) {
  SceneDescription s = resolveScene(name);
  s.width = kWidth;
  s.height = kHeight;
  return s;
}

struct Agreement {
  std::uint64_t covered = 0, agree = 0, far_from_edges = 0;
};

// Reference shadow term of every pixel: cast from the eye through the pixel centre, then
// towards the light; a surface whose visible side faces away from the light is unlit.
Agreement compareWithRayCast(const Walkthrough& walk, std::uint32_t index,
                             const golden::FrameResult& bf, const golden::DepthBuffer& depth) {
  std::vector<std::array<glm::dvec3, 3>> world;
  for (const SceneMesh& m : walk.meshes(index)) {
    for (const auto& t : m.mesh.triangles) {
      world.push_back({glm::dvec3(m.mesh.positions[t[0]]), glm::dvec3(m.mesh.positions[t[1]]),
                       glm::dvec3(m.mesh.positions[t[2]])});
    }
  }
  const test::RayCaster caster(world);
  const Camera cam = walk.camera(index);
  const glm::vec4 light = walk.light(index);
  const glm::dmat4 inv =
      glm::inverse(glm::dmat4(cam.viewProjection(static_cast<float>(kWidth) / kHeight)));
  const glm::dvec3 eye(cam.eye);
  std::vector<int> ref(std::size_t{kWidth} * kHeight, -1);
  std::vector<double> dist(ref.size(), 0.0);
  for (std::uint32_t py = 0; py < kHeight; ++py) {
    for (std::uint32_t px = 0; px < kWidth; ++px) {
      const glm::dvec4 p = inv * glm::dvec4(2.0 * (px + 0.5) / kWidth - 1.0,
                                            2.0 * (py + 0.5) / kHeight - 1.0, 0.0, 1.0);
      const glm::dvec3 dir = glm::normalize(glm::dvec3(p) / p.w - eye);
      const auto hit = caster.closest(eye, dir, 1e-9, 1e30);
      if (!hit) continue;
      const glm::dvec3 x = eye + hit->t * dir;
      const auto& tri = caster.triangle(hit->triangle);
      const glm::dvec3 n = glm::cross(tri[1] - tri[0], tri[2] - tri[0]);
      const glm::dvec3 to_light =
          light.w == 0.0f ? glm::dvec3(light) : glm::dvec3(light) / double(light.w) - x;
      const bool faces_away = (glm::dot(n, to_light) > 0.0) != (glm::dot(n, eye - x) > 0.0);
      const double scale = std::max(1.0, glm::length(x)) * 1e-6;
      const bool occluded = caster.any(x, light.w == 0.0f ? glm::normalize(to_light) : to_light,
                                       light.w == 0.0f ? scale : scale / glm::length(to_light),
                                       light.w == 0.0f ? 1e30 : 1.0 - 1e-9);
      ref[static_cast<std::size_t>(py) * kWidth + px] = faces_away || occluded ? 1 : 0;
      dist[static_cast<std::size_t>(py) * kWidth + px] = hit->t;
    }
  }
  Agreement a;
  auto at = [](std::int64_t x, std::int64_t y) {
    return static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
  };
  for (std::int64_t py = 0; py < kHeight; ++py) {
    for (std::int64_t px = 0; px < kWidth; ++px) {
      const std::size_t i = at(px, py);
      if (!(depth.data()[i] < 1.0f)) continue;
      ++a.covered;
      const int mine = bf.shadow_mask[i];
      if (ref[i] == mine) {
        ++a.agree;
        continue;
      }
      // A shadow edge (either mask changes) or a silhouette (coverage or distance jumps)
      // within two pixels.
      bool near_edge = false;
      for (std::int64_t dy = -2; dy <= 2 && !near_edge; ++dy) {
        for (std::int64_t dx = -2; dx <= 2 && !near_edge; ++dx) {
          const std::int64_t x = px + dx, y = py + dy;
          if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
          const std::size_t j = at(x, y);
          near_edge = bf.shadow_mask[j] != mine || ref[j] != ref[i] || ref[j] < 0 ||
                      !(depth.data()[j] < 1.0f) ||
                      std::fabs(dist[j] - dist[i]) > 0.05 * std::max(dist[i], dist[j]);
        }
      }
      if (!near_edge) ++a.far_from_edges;
    }
  }
  return a;
}

class Scene : public testing::TestWithParam<std::string> {};

TEST_P(Scene, AgreesWithRayCastAndRendersExactly) {
  const Walkthrough walk(reduced(GetParam()));
  ASSERT_GE(walk.frameCount(), 8u);
  const std::uint32_t last = walk.frameCount() - 1;
  for (std::uint32_t index : {0u, last / 2, last}) {
    const golden::Frame f = walk.frame(index);
    const golden::FrameContext ctx(f);
    // Capped (Z-fail) volumes are closed in the counting sense: every edge's signed
    // multiplicity is zero. Z-pass volumes leave their caps out and are open there.
    for (const auto& v : ctx.volumes) {
      if (v.method == golden::StencilMethod::ZFail) {
        EXPECT_EQ(v.open_input_edges, 0u) << GetParam() << " frame " << index << " volume " << v.id;
      }
    }
    // Which also keeps DB's whole precondition, bounds included (docs/golden.md).
    EXPECT_EQ(golden::firstDepthBoundsViolation(f), std::nullopt)
        << GetParam() << " frame " << index;
    const auto bf = golden::renderShadows(ctx, {golden::Algorithm::BruteForce, 8});
    for (golden::Algorithm alg : {golden::Algorithm::DepthBounds, golden::Algorithm::Hierarchical,
                                  golden::Algorithm::HierarchicalBounds}) {
      const auto r = golden::renderShadows(ctx, {alg, 8});
      ASSERT_EQ(r.shadow_mask, bf.shadow_mask)
          << GetParam() << " frame " << index << " " << golden::algorithmLabel(alg);
    }
    const Agreement a = compareWithRayCast(walk, index, bf, ctx.depth);
    const double agreement =
        static_cast<double>(a.agree) / static_cast<double>(std::max<std::uint64_t>(a.covered, 1));
    std::printf(
        "%s frame %u: %llu covered pixels, agreement %.4f%%, %llu disagreements away from edges\n",
        GetParam().c_str(), index, static_cast<unsigned long long>(a.covered), 100.0 * agreement,
        static_cast<unsigned long long>(a.far_from_edges));
    RecordProperty("agreement_frame_" + std::to_string(index), std::to_string(agreement));
    EXPECT_GT(a.covered, 0u);
    EXPECT_GE(agreement, 0.995) << GetParam() << " frame " << index;
    EXPECT_EQ(a.far_from_edges, 0u) << GetParam() << " frame " << index;
  }
}

TEST_P(Scene, SameFrameGivesAByteIdenticalStream) {
  const std::string base = testing::TempDir() + "hsvsim_scene_" + GetParam();
  for (int run = 0; run < 2; ++run) {
    const Walkthrough walk(reduced(GetParam()));
    writeStream(base + std::to_string(run) + ".hsvb", {walk.frame(walk.frameCount() / 2)});
  }
  auto slurp = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(slurp(base + "0.hsvb"), slurp(base + "1.hsvb"));
  std::remove((base + "0.hsvb").c_str());
  std::remove((base + "1.hsvb").c_str());
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, Scene, testing::ValuesIn(builtInSceneNames()),
                         [](const testing::TestParamInfo<std::string>& p) {
                           return test::testNameOf(p.param);
                         });

TEST(SceneDescription, ErrorsNameTheKey) {
  auto error = [](const std::string& text) {
    try {
      parseSceneDescription(nlohmann::json::parse(text), "test.json", ".");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string camera = R"("camera": {"path": [{"eye": [0, 1, 5], "target": [0, 0, 0]}]})";
  const std::string light = R"("light": {"path": [{"position": [0, 5, 0]}]})";
  // A description with a valid camera and light, and `rest` after them.
  auto described = [&](const std::string& rest) { return "{" + camera + "," + light + rest + "}"; };
  EXPECT_EQ(error(R"({"frames": 2})"), "test.json: camera: missing");
  EXPECT_EQ(error(described(R"(, "objects": [], "resolutoin": [1, 1])")),
            "test.json: resolutoin: unknown key");
  EXPECT_EQ(error(described(R"(, "objects": [{"model": "x", "scale": -1}])")),
            "test.json: objects[0].scale: must be in [0.000001, 1000000.000000]");
  EXPECT_EQ(error(described(R"(, "objects": [{"floor": {"cells": 0}}])")),
            "test.json: objects[0].floor.cells: must be in 1..1000");
  EXPECT_EQ(error("{" + camera + R"(, "light": {"type": "spot", "path": []}, "objects": []})"),
            "test.json: light.type: expected \"point\" or \"directional\"");
  EXPECT_EQ(error(described(R"(, "objects": [{"floor": {}, "model": "y"}])")),
            "test.json: objects[0]: needs exactly one of model, floor, tiers, boxes");
  EXPECT_NE(
      error(R"({"camera": {"path": [{"eye": [0, 0, 0], "target": [0, 0, 0]}]}})").find("coincide"),
      std::string::npos);
  EXPECT_THROW(resolveScene("no-such-scene"), SceneError);
}

}  // namespace
}  // namespace hsvsim::stimuli
