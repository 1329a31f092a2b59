#pragma once
// The hardware units' part of the functional coverage model (docs/verification.md,
// "Coverage"): each point sampled by the unit where the event happens.

#include <cstddef>
#include <cstdint>

#include "golden/frame.h"
#include "golden/tile_tests.h"
#include "tlm/coverage.h"

namespace hsvsim::modules {

// Appendix A's cases of a (triangle, tile) pair in Stage 1. "Counted" is the side of the
// tile's depth range where the triangle changes the stencil (behind for Z-fail, in front
// for Z-pass); "inside" that the triangle covers the tile's sample point.
enum Stage1Case : std::size_t {
  kStage1Boundary,
  kStage1UncountedSide,
  kStage1CountedInsideFrontFacing,
  kStage1CountedInsideBackFacing,
  kStage1CountedOutside,
};

// Stage 2's path for one pair of H and H+DB.
enum Stage2Path : std::size_t {
  kStage2FsSkip,                // the tile is fully in shadow: nothing to do
  kStage2FromPsvStencil,        // not a boundary tile, in shadow: Smin = Smax = the PSV stencil
  kStage2Lit,                   // not a boundary tile, lit
  kStage2ZCulled,               // a boundary tile the triangle cannot change (zmin / zmax)
  kStage2PerPixelBoundary,      // per pixel: a boundary tile
  kStage2PerPixelUnclassified,  // per pixel: the volume's classification was not complete
};

enum SetupEvent : std::size_t {
  kSetupUnclipped,
  kSetupNearPlane,   // a vertex in front of the near plane
  kSetupAtInfinity,  // a vertex with w = 0
  kSetupSplit,       // clipping gave more than one triangle
  kSetupCulled,      // nothing left after clipping (outside, or of no area)
  kSetupOpenEdge,    // an edge no other triangle of the volume runs the other way
};

struct UnitCoverage {
  mem::Coverpoint& setup;
  mem::Coverpoint& stage1_case;
  mem::Coverpoint& stage1_case_by_tile_size;
  mem::Coverpoint& stage1_case_by_method;
  mem::Coverpoint& stage1_depth_bounds;
  mem::Coverpoint& stage1_clear_block;
  mem::Coverpoint& stage1_shared_sample;
  mem::Coverpoint& psv_pool;
  mem::Coverpoint& delay_stream;
  mem::Coverpoint& stage2_path;
  mem::Coverpoint& stage2_first;
  mem::Coverpoint& stage2_smin_smax;
  mem::Coverpoint& overflow_by_algorithm;
};

// The points, registered on first use.
const UnitCoverage& unitCoverage();

// The bin names, for traces too.
const char* stage1CaseName(Stage1Case c);
const char* stage2PathName(Stage2Path p);

// The column of a tile size (4, 8, 16, 32) in stage1.case_x_tile_size.
std::size_t tileSizeColumn(std::uint32_t tile_size);

// The case of a pair that is not a boundary pair.
inline Stage1Case nonBoundaryCase(bool counted, bool inside, bool front_facing) {
  if (!counted) return kStage1UncountedSide;
  if (!inside) return kStage1CountedOutside;
  return front_facing ? kStage1CountedInsideFrontFacing : kStage1CountedInsideBackFacing;
}

}  // namespace hsvsim::modules
