#pragma once
// A shadow volume ready for rasterization: every triangle clipped and set up, with the
// edges that do not close the volume marked open. Stage 1's tile classification is exact
// only where the volume is closed (paper, Section 3.1); an open edge crossing a tile makes
// that tile a boundary tile, so H stays exact on open meshes and near-plane clipping too.

#include <cstdint>
#include <vector>

#include "golden/frame.h"
#include "golden/raster_triangle.h"
#include "golden/triangle_setup.h"

namespace hsvsim::golden {

struct PreparedVolume {
  std::uint32_t id = 0;
  StencilMethod method = StencilMethod::ZFail;
  DepthBounds bounds;  // [0, 1] when the stream gives none
  bool has_bounds = false;
  std::vector<RasterTriangle> triangles;
  // The set-up pieces of input triangle i are triangles[piece_begin[i], piece_begin[i + 1]).
  std::vector<std::uint32_t> piece_begin;
  std::uint64_t input_triangles = 0;
  std::uint64_t open_input_edges = 0;  // input edges whose signed multiplicity is not zero
};

PreparedVolume prepareVolume(const ShadowVolume& volume, const TriangleSetup& setup);

// Per input triangle, whether each of its edges is open: the signed count of the edge over
// the volume (+1 for each use a->b, -1 for each use b->a) is not zero.
std::vector<std::array<bool, 3>> findOpenEdges(const std::vector<ClipTriangle>& triangles);

}  // namespace hsvsim::golden
