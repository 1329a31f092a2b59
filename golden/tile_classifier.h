#pragma once
// The per-(triangle, tile) decisions of the paper's Appendix A, shared by the golden model
// and the hardware units so that both classify every tile the same way.

#include <cstdint>

#include "golden/frame.h"
#include "golden/raster_triangle.h"
#include "golden/stencil_op.h"
#include "golden/tile_tests.h"

namespace hsvsim::golden {

// The depth relation of a triangle to a tile under which the triangle changes the
// stencil of the whole tile: behind for Z-fail, in front for Z-pass.
constexpr DepthRelation countedRelation(StencilMethod m) {
  return countsWhenBehind(m) ? DepthRelation::Behind : DepthRelation::InFront;
}

// zmin / zmax culling: the triangle lies wholly on the side of the tile's depth range
// where its fragments leave the stencil unchanged.
constexpr bool zCulled(StencilMethod m, DepthRelation relation) {
  return relation == (countsWhenBehind(m) ? DepthRelation::InFront : DepthRelation::Behind);
}

// The depth-bounds test of a tile: its depth range lies wholly outside the volume's
// bounds, so the volume can shadow none of its pixels (DB, H+DB).
constexpr bool outsideDepthBounds(const DepthBounds& bounds, float zmin, float zmax) {
  return zmax < bounds.zmin || zmin > bounds.zmax;
}

enum class Stage1Outcome : std::uint8_t {
  Boundary,  // the triangle may cut the tile's 3D box (or an open edge crosses it)
  Sample,    // the triangle changes the stencil of the tile's sample point
  None,      // the triangle leaves the tile's classification unchanged
};

// Stage 1 for one pair the low-resolution rasterizer visited; rect is the tile's pixels.
// The sample point is the centre of the tile's first pixel.
inline Stage1Outcome stage1Outcome(const RasterTriangle& t, const PixelRect& rect,
                                   StencilMethod method, DepthRelation relation) {
  const bool counted = relation == countedRelation(method);
  if (relation == DepthRelation::Straddles ||
      (counted && t.has_open_edge && openEdgeMayCrossRect(t, rect))) {
    return Stage1Outcome::Boundary;
  }
  if (counted && t.covers(rect.x0, rect.y0)) return Stage1Outcome::Sample;
  return Stage1Outcome::None;
}

// What a Sample outcome adds to the tile's PSV stencil (mod 256).
inline std::int8_t sampleDelta(const RasterTriangle& t, StencilMethod method) {
  return stencilDelta(method, t.front_facing, !countsWhenBehind(method));
}

}  // namespace hsvsim::golden
