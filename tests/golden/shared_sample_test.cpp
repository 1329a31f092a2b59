// The 2x2 shared sample point's rules (golden/shared_sample.h), without SystemC: groups,
// the corner test and when a tile of a group must be a boundary tile.

#include <gtest/gtest.h>

#include "golden/raster_triangle.h"
#include "golden/shared_sample.h"

namespace hsvsim::golden {
namespace {

constexpr std::uint32_t kWidth = 72, kHeight = 64, kTile = 8;  // 9x8 tiles, 5x4 groups

// A triangle over the whole viewport at one window depth.
RasterTriangle flatTriangle(float window_depth) {
  const float z = 2.0f * window_depth - 1.0f;
  return setupTriangle(
      {toWindow({-3, -3, z, 1}, kWidth, kHeight), toWindow({3, -3, z, 1}, kWidth, kHeight),
       toWindow({0, 3, z, 1}, kWidth, kHeight)},
      {false, false, false}, kWidth, kHeight);
}

// Tiles of group 0 at depths 0.5 and 0.95, every other tile at 0.5.
SharedSampleGroups groupsWithSplitDepth(const TileGrid& grid) {
  TileDepthRange depth;
  depth.zmin.assign(grid.tileCount(), 0.5f);
  depth.zmax.assign(grid.tileCount(), 0.5f);
  depth.zmin[grid.tileIndex(1, 0)] = depth.zmax[grid.tileIndex(1, 0)] = 0.95f;
  SharedSampleGroups groups(grid);
  groups.setDepth(depth);
  return groups;
}

TEST(SharedSample, GroupsAreTwoByTwoTilesAndTheLastColumnIsIncomplete) {
  const TileGrid grid(kWidth, kHeight, kTile);
  const SharedSampleGroups groups(grid);
  EXPECT_EQ(groups.groupOf(grid.tileIndex(0, 0)), 0);
  EXPECT_EQ(groups.groupOf(grid.tileIndex(1, 1)), 0);
  EXPECT_EQ(groups.groupOf(grid.tileIndex(2, 0)), 1);
  EXPECT_EQ(groups.groupOf(grid.tileIndex(0, 2)), 5);
  EXPECT_TRUE(groups.complete(groups.groupOf(grid.tileIndex(7, 7))));
  EXPECT_FALSE(groups.complete(groups.groupOf(grid.tileIndex(8, 0))));
  EXPECT_EQ(groups.cornerPixelX(1), 3 * static_cast<std::int32_t>(kTile));
  EXPECT_EQ(groups.cornerPixelY(5), 3 * static_cast<std::int32_t>(kTile));
}

TEST(SharedSample, GroupDepthRangeSpansItsTiles) {
  const TileGrid grid(kWidth, kHeight, kTile);
  const SharedSampleGroups groups = groupsWithSplitDepth(grid);
  EXPECT_EQ(groups.zmin(0), 0.5f);
  EXPECT_EQ(groups.zmax(0), 0.95f);
  EXPECT_EQ(groups.zmax(1), 0.5f);
}

TEST(SharedSample, IncompleteGroupHasNoCornerAndOnlyBoundaryTiles) {
  const TileGrid grid(kWidth, kHeight, kTile);
  const SharedSampleGroups groups = groupsWithSplitDepth(grid);
  const RasterTriangle t = flatTriangle(0.99f);
  const std::int32_t group = groups.groupOf(grid.tileIndex(8, 0));
  const SharedCorner corner = testSharedCorner(t, StencilMethod::ZFail, groups, group);
  EXPECT_FALSE(corner.covered);
  EXPECT_FALSE(corner.counted);
  EXPECT_TRUE(sharedSampleBoundary(t, grid.tileRect(8, 0), StencilMethod::ZFail,
                                   DepthRelation::Behind, false, corner));
}

TEST(SharedSample, TriangleBehindTheWholeGroupCountsAtTheCornerWithoutBoundaries) {
  const TileGrid grid(kWidth, kHeight, kTile);
  const SharedSampleGroups groups = groupsWithSplitDepth(grid);
  const RasterTriangle t = flatTriangle(0.99f);
  const SharedCorner corner = testSharedCorner(t, StencilMethod::ZFail, groups, 0);
  EXPECT_TRUE(corner.covered);
  EXPECT_TRUE(corner.counted);
  EXPECT_FALSE(sharedSampleBoundary(t, grid.tileRect(0, 0), StencilMethod::ZFail,
                                    DepthRelation::Behind, true, corner));
  // Z-pass counts what lies in front: the same triangle is not counted there.
  EXPECT_FALSE(testSharedCorner(t, StencilMethod::ZPass, groups, 0).counted);
}

TEST(SharedSample, TileThatDisagreesWithItsGroupAboutTheCornerIsBoundary) {
  const TileGrid grid(kWidth, kHeight, kTile);
  const SharedSampleGroups groups = groupsWithSplitDepth(grid);
  // Behind tile (0, 0) at 0.5, in front of tile (1, 0) at 0.95, so straddling the group.
  const RasterTriangle t = flatTriangle(0.7f);
  const SharedCorner corner = testSharedCorner(t, StencilMethod::ZFail, groups, 0);
  EXPECT_TRUE(corner.covered);
  EXPECT_FALSE(corner.counted);
  EXPECT_TRUE(sharedSampleBoundary(t, grid.tileRect(0, 0), StencilMethod::ZFail,
                                   DepthRelation::Behind, true, corner));
  EXPECT_FALSE(sharedSampleBoundary(t, grid.tileRect(1, 0), StencilMethod::ZFail,
                                    DepthRelation::InFront, true, corner));
  EXPECT_TRUE(sharedSampleBoundary(t, grid.tileRect(1, 0), StencilMethod::ZFail,
                                   DepthRelation::Straddles, true, corner));
}

}  // namespace
}  // namespace hsvsim::golden
