// DB's precondition as depthBoundsViolation checks it: a closed volume inside its bounds
// keeps it; an open one, one reaching outside its bounds, a Z-fail volume beyond the far
// plane and a Z-pass volume through the near plane break it, each named.

#include <gtest/gtest.h>

#include "golden/depth_bounds_precondition.h"

namespace hsvsim::golden {
namespace {

// A closed, consistently oriented tetrahedron at window depths [0.4, 0.6].
ShadowVolume tetrahedron(float zmin, float zmax) {
  const glm::vec4 a(-0.5f, -0.5f, -0.2f, 1.0f), b(0.5f, -0.5f, 0.0f, 1.0f),
      c(0.0f, 0.5f, 0.2f, 1.0f), d(0.0f, 0.0f, 0.1f, 1.0f);
  ShadowVolume v;
  v.id = 4;
  v.bounds = DepthBounds{zmin, zmax};
  v.triangles = {{{a, b, c}}, {{a, c, d}}, {{a, d, b}}, {{b, d, c}}};
  return v;
}

TEST(DepthBoundsPrecondition, ClosedVolumeInsideItsBoundsKeepsIt) {
  EXPECT_EQ(depthBoundsViolation(tetrahedron(0.3f, 0.7f), 64, 64), std::nullopt);
  ShadowVolume unbounded = tetrahedron(0.0f, 1.0f);
  unbounded.bounds.reset();
  unbounded.triangles.pop_back();
  EXPECT_EQ(depthBoundsViolation(unbounded, 64, 64), std::nullopt) << "no bounds, no test";
}

TEST(DepthBoundsPrecondition, OpenVolumeIsNamed) {
  ShadowVolume open = tetrahedron(0.3f, 0.7f);
  open.triangles.pop_back();
  const auto why = depthBoundsViolation(open, 64, 64);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("volume 4 is a Z-fail volume that is not closed: an edge of its triangle 0"),
            std::string::npos)
      << *why;
  // Z-pass volumes come without caps.
  open.method = StencilMethod::ZPass;
  EXPECT_EQ(depthBoundsViolation(open, 64, 64), std::nullopt);
}

TEST(DepthBoundsPrecondition, TriangleOutsideItsBoundsIsNamed) {
  const auto why = depthBoundsViolation(tetrahedron(0.45f, 0.55f), 64, 64);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("volume 4 reaches window depths ["), std::string::npos) << *why;
  EXPECT_NE(why->find("outside its bounds [0.449999988, 0.550000012] (triangle 0)"),
            std::string::npos)
      << *why;
}

TEST(DepthBoundsPrecondition, FarPlaneCutsZFailAndNearPlaneCutsZPass) {
  ShadowVolume far = tetrahedron(0.0f, 1.0f);
  far.triangles[0].v[2].z = 1.5f;
  far.triangles[1].v[1].z = 1.5f;
  far.triangles[3].v[2].z = 1.5f;
  const auto f = depthBoundsViolation(far, 64, 64);
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("volume 4 is a Z-fail volume cut by the far plane"), std::string::npos) << *f;

  ShadowVolume near = tetrahedron(0.0f, 1.0f);
  near.method = StencilMethod::ZPass;
  for (auto& t : near.triangles) {
    for (auto& v : t.v) v.z -= 1.5f;
  }
  const auto n = depthBoundsViolation(near, 64, 64);
  ASSERT_TRUE(n);
  EXPECT_NE(n->find("volume 4 is a Z-pass volume cut by the near plane"), std::string::npos) << *n;
}

TEST(DepthBoundsPrecondition, FirstBreakingVolumeOfAFrame) {
  Frame f;
  f.width = f.height = 64;
  f.volumes = {tetrahedron(0.3f, 0.7f), tetrahedron(0.5f, 0.6f)};
  f.volumes[1].id = 9;
  const auto why = firstDepthBoundsViolation(f);
  ASSERT_TRUE(why);
  EXPECT_EQ(why->rfind("volume 9 ", 0), 0u) << *why;
}

}  // namespace
}  // namespace hsvsim::golden
