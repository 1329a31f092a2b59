#pragma once
// The 2x2 shared sample point of the paper's Section 5.1: four tiles in a 2x2 group share
// one sample point, at the corner they share, and one PSV stencil (4 bits per tile: the
// shared 8-bit stencil over four tiles, plus each tile's boundary and `first` bits).
//
// For the shared stencil to hold for every tile of the group, Stage 1 tests each tile over
// its pixels grown by one pixel toward the shared corner (so that the corner lies inside
// every tile's tested rectangle), counts at the corner the triangles on the counted side of
// the group's depth range [min zmin, max zmax] (judged over the 2x2 pixel centres around the
// corner), and makes a tile a boundary tile when a triangle covering the corner lies on the
// counted side of the tile's own range but not of the group's, or the other way round. A
// tile whose group lacks a tile (at the right and top screen edges) is always a boundary
// tile. docs/hardware.md gives the argument. Used by the hardware's Stage 1; the golden
// renderer's H keeps one sample point per tile, which gives the same stencil buffer.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "golden/depth_buffer.h"
#include "golden/fixed_point.h"
#include "golden/raster_triangle.h"
#include "golden/tile_classifier.h"
#include "golden/tile_grid.h"
#include "golden/tile_tests.h"

namespace hsvsim::golden {

class SharedSampleGroups {
 public:
  explicit SharedSampleGroups(const TileGrid& grid)
      : grid_(grid),
        groups_x_((grid.tilesX() + 1) / 2),
        groups_y_((grid.tilesY() + 1) / 2),
        zmin_(static_cast<std::size_t>(groups_x_) * groups_y_),
        zmax_(zmin_.size()) {}

  std::int32_t groupOf(std::int32_t tile) const {
    return tile / grid_.tilesX() / 2 * groups_x_ + tile % grid_.tilesX() / 2;
  }
  bool complete(std::int32_t group) const {
    const std::int32_t gx = group % groups_x_, gy = group / groups_x_;
    return 2 * gx + 1 < grid_.tilesX() && 2 * gy + 1 < grid_.tilesY();
  }
  // The shared corner, in sub-pixel units relative to pixel centres, and the first of the
  // 2x2 pixels around it (columns cx - 1, cx; rows cy - 1, cy).
  std::int64_t sampleX(std::int32_t group) const {
    return pixelCentre(cornerPixelX(group)) - kSubpixelOne / 2;
  }
  std::int64_t sampleY(std::int32_t group) const {
    return pixelCentre(cornerPixelY(group)) - kSubpixelOne / 2;
  }
  std::int32_t cornerPixelX(std::int32_t group) const {
    return (2 * (group % groups_x_) + 1) * grid_.tileSize();
  }
  std::int32_t cornerPixelY(std::int32_t group) const {
    return (2 * (group / groups_x_) + 1) * grid_.tileSize();
  }

  // The groups' depth ranges from the tiles' (complete groups only are used).
  void setDepth(const TileDepthRange& tiles) {
    for (std::size_t g = 0; g < zmin_.size(); ++g) {
      zmin_[g] = 1.0f;
      zmax_[g] = 0.0f;
    }
    for (std::int32_t tile = 0; tile < grid_.tileCount(); ++tile) {
      const std::size_t g = static_cast<std::size_t>(groupOf(tile));
      zmin_[g] = std::min(zmin_[g], tiles.zmin[tile]);
      zmax_[g] = std::max(zmax_[g], tiles.zmax[tile]);
    }
  }
  float zmin(std::int32_t group) const { return zmin_[group]; }
  float zmax(std::int32_t group) const { return zmax_[group]; }

 private:
  TileGrid grid_;
  std::int32_t groups_x_, groups_y_;
  std::vector<float> zmin_, zmax_;
};

// A triangle at a group's shared corner: whether it covers the corner, and whether it lies
// there on the counted side of the group's depth range (judged over the 2x2 pixel centres
// around the corner). Both false for an incomplete group.
struct SharedCorner {
  bool covered = false;
  bool counted = false;
};

inline SharedCorner testSharedCorner(const RasterTriangle& t, StencilMethod method,
                                     const SharedSampleGroups& groups, std::int32_t group) {
  SharedCorner corner;
  if (!groups.complete(group)) return corner;
  corner.covered = t.coversPoint(groups.sampleX(group), groups.sampleY(group));
  if (corner.covered) {
    const std::int32_t cx = groups.cornerPixelX(group), cy = groups.cornerPixelY(group);
    corner.counted = classifyDepth(depthRowBound(t, cy - 1, cy), cx - 1, cx, groups.zmin(group),
                                   groups.zmax(group)) == countedRelation(method);
  }
  return corner;
}

// Whether the triangle makes a tile of a group a boundary tile, given its depth relation to
// the tile's own range over `rect` (the tile grown toward the corner). The group's shared
// stencil takes the corner's count; a tile whose own range disagrees with the group's about
// a covering triangle cannot take it.
inline bool sharedSampleBoundary(const RasterTriangle& t, const PixelRect& rect,
                                 StencilMethod method, DepthRelation relation, bool group_complete,
                                 SharedCorner corner) {
  const bool counted = relation == countedRelation(method);
  return !group_complete || relation == DepthRelation::Straddles ||
         (counted && t.has_open_edge && openEdgeMayCrossRect(t, rect)) ||
         (corner.covered && counted != corner.counted);
}

}  // namespace hsvsim::golden
