#pragma once
// Conservative tests of a triangle against the 3D box of a tile: the tile's pixel-centre
// rectangle times [zmin, zmax]. These are the "early occlusion test" of the paper
// (Section 5.1) and the heart of Stage 1: any answer other than Straddles must hold for
// every pixel the per-pixel rasterizer could touch, under floating-point rounding.

#include <cstdint>

#include "golden/raster_triangle.h"

namespace hsvsim::golden {

enum class DepthRelation : std::uint8_t {
  Behind,     // depthAt(p) >= zmax at every pixel of the rect the triangle covers
  InFront,    // depthAt(p) <  zmin at every pixel of the rect the triangle covers
  Straddles,  // neither could be proven
};

// Whether the closed triangle may intersect the closed rectangle spanned by the pixel
// centres of r (non-empty). False only when they are provably disjoint. Degenerate
// triangles are tested by their bounding box.
bool mayIntersectRect(const RasterTriangle& t, const PixelRect& r);

// Whether one of the triangle's open edges may cross the closed rectangle of r.
bool openEdgeMayCrossRect(const RasterTriangle& t, const PixelRect& r);

DepthRelation classifyDepth(const RasterTriangle& t, const PixelRect& r, float zmin, float zmax);

}  // namespace hsvsim::golden
