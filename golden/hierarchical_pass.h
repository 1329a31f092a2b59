#pragma once
// The shadow pass of H and H+DB for one volume: Stage 1 classifies tiles into a PSV
// buffer, Stage 2 uses it with the hierarchical stencil (paper, Appendix A).

#include "golden/hierarchical_stencil.h"
#include "golden/pixel_coverage.h"
#include "golden/prepared_volume.h"
#include "golden/shadow_renderer.h"
#include "golden/tile_grid.h"
#include "golden/tile_tests.h"

namespace hsvsim::golden {

struct ShadowPassTarget {
  const DepthBuffer& depth;
  const TileDepthRange& tile_depth;
  const TileGrid& grid;
  StencilBuffer& stencil;
  Counters& counters;
  TileSelection& selection;  // scratch for the per-triangle rasterization
};

class HierarchicalPass {
 public:
  // clear_block_pixels: a power of two, at least the tile size.
  HierarchicalPass(const TileGrid& grid, bool depth_bounds,
                   std::uint32_t clear_block_pixels = kDefaultClearBlockPixels);

  // The hardware's `first` bit is not kept: Stage 2 takes every classified tile's first
  // visit up front (stage2).
  struct PsvEntry {
    std::uint8_t stencil = 0;
    bool boundary = false;
  };

  void renderVolume(const PreparedVolume& volume, ShadowPassTarget& target);

  // The steps renderVolume takes, for tests that inspect the PSV buffer between them.
  void stage1(const PreparedVolume& volume, ShadowPassTarget& target);
  void stage2(const PreparedVolume& volume, ShadowPassTarget& target);
  void finishVolume(ShadowPassTarget& target);
  // Valid between stage1 and finishVolume: whether Stage 1 classified the tile, and how.
  bool classified(std::int32_t tile) const { return touched_[tile] != 0; }
  const PsvEntry& psvEntry(std::int32_t tile) const { return psv_[tile]; }

  HierarchicalStencil& stencil() { return hstencil_; }
  TileClassification& classification() { return classes_; }

 private:
  bool boundsReject(const PreparedVolume& volume, const ShadowPassTarget& target,
                    std::int32_t tile) const;
  void touch(std::int32_t tile, Counters& counters);

  // A (triangle, tile) pair Stage 1 classified. Stage 2 in hardware rasterizes the same
  // triangles again at low resolution and gets the same answers; the golden model keeps
  // Stage 1's instead of recomputing them.
  struct TileVisit {
    std::uint32_t triangle;
    std::int32_t tile;
    RectCoverage coverage;
    DepthRelation relation;
  };
  std::vector<TileVisit> visits_;

  TileGrid grid_;
  bool depth_bounds_;
  HierarchicalStencil hstencil_;
  TileClassification classes_;
  std::vector<PsvEntry> psv_;
  std::vector<std::uint8_t> touched_;
  std::vector<std::int32_t> touched_list_;
  std::vector<std::uint8_t> dirty_;
  std::vector<std::int32_t> dirty_list_;
  std::vector<std::uint8_t> clear_block_done_;
  std::vector<std::int32_t> clear_block_of_tile_;
  std::vector<std::int32_t> cleared_blocks_;
  std::int32_t blocks_x_ = 0;
};

}  // namespace hsvsim::golden
