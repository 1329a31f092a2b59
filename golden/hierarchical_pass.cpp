#include "golden/hierarchical_pass.h"

#include <algorithm>

#include "golden/stencil_op.h"
#include "golden/tile_classifier.h"
#include "golden/tile_stencil_range.h"
#include "golden/tile_traversal.h"

namespace hsvsim::golden {

HierarchicalPass::HierarchicalPass(const TileGrid& grid, bool depth_bounds,
                                   std::uint32_t clear_block_pixels)
    : grid_(grid),
      depth_bounds_(depth_bounds),
      hstencil_(grid.tileCount()),
      psv_(grid.tileCount()),
      touched_(grid.tileCount(), 0),
      dirty_(grid.tileCount(), 0) {
  classes_.boundary.assign(grid.tileCount(), 0);
  classes_.per_pixel.assign(grid.tileCount(), 0);
  classes_.lowres_shadow.assign(grid.tileCount(), 0);
  const auto block = static_cast<std::int32_t>(clear_block_pixels);
  blocks_x_ = (grid.width() + block - 1) / block;
  const std::int32_t blocks_y = (grid.height() + block - 1) / block;
  clear_block_done_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y, 0);
  clear_block_of_tile_.resize(grid.tileCount());
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      clear_block_of_tile_[grid.tileIndex(tx, ty)] =
          (ty * grid.tileSize() / block) * blocks_x_ + tx * grid.tileSize() / block;
    }
  }
}

bool HierarchicalPass::boundsReject(const PreparedVolume& volume, const ShadowPassTarget& target,
                                    std::int32_t tile) const {
  if (!depth_bounds_) return false;
  return outsideDepthBounds(volume.bounds, target.tile_depth.zmin[tile],
                            target.tile_depth.zmax[tile]);
}

void HierarchicalPass::touch(std::int32_t tile, Counters& counters) {
  if (touched_[tile]) return;
  touched_[tile] = 1;
  touched_list_.push_back(tile);
  psv_[tile] = PsvEntry{};
  // The PSV buffer is cleared lazily, one clear block at a time (Section 5).
  const std::int32_t block = clear_block_of_tile_[tile];
  if (!clear_block_done_[block]) {
    clear_block_done_[block] = 1;
    cleared_blocks_.push_back(block);
    ++counters.psv_clears;
  }
}

void HierarchicalPass::renderVolume(const PreparedVolume& volume, ShadowPassTarget& target) {
  stage1(volume, target);
  stage2(volume, target);
  finishVolume(target);
}

void HierarchicalPass::stage1(const PreparedVolume& volume, ShadowPassTarget& target) {
  Counters& c = target.counters;
  const float* zmin = target.tile_depth.zmin.data();
  const float* zmax = target.tile_depth.zmax.data();
  // Held locally: the loop body stores through pointers that could alias the members.
  PsvEntry* const psv = psv_.data();
  const std::uint8_t* const touched_tiles = touched_.data();
  std::uint64_t visited = 0, bounds_rejected = 0, psv_reads = 0, psv_writes = 0;
  visits_.clear();
  for (std::size_t i = 0; i < volume.triangles.size(); ++i) {
    const RasterTriangle& t = volume.triangles[i];
    const std::int8_t sample_delta = sampleDelta(t, volume.method);
    forEachTouchedTile(grid_, t, [&](const TouchedTile& touched) {
      const std::int32_t tile = touched.index;
      ++visited;
      if (boundsReject(volume, target, tile)) {
        ++bounds_rejected;
        return;
      }
      if (!touched_tiles[tile]) touch(tile, c);
      PsvEntry& e = psv[tile];
      ++psv_reads;
      const DepthRelation rel = touched.classify(zmin[tile], zmax[tile]);
      // Field by field: a temporary copied in whole stalls on store forwarding.
      TileVisit& visit = visits_.emplace_back();
      visit.triangle = static_cast<std::uint32_t>(i);
      visit.tile = tile;
      visit.coverage = touched.coverage;
      visit.relation = rel;
      switch (stage1Outcome(t, touched.rect, volume.method, rel)) {
        case Stage1Outcome::Boundary:
          if (!e.boundary) {
            e.boundary = true;
            ++psv_writes;
          }
          break;
        case Stage1Outcome::Sample:
          e.stencil = static_cast<std::uint8_t>(e.stencil + sample_delta);
          ++psv_writes;
          break;
        case Stage1Outcome::None:
          break;
      }
    });
  }
  c.triangle_tiles_visited += visited;
  c.triangle_tiles_bounds_rejected += bounds_rejected;
  c.psv_reads += psv_reads;
  c.psv_writes += psv_writes;
  for (std::int32_t tile : touched_list_) {
    recordVolumeTileClass(tile, psv_[tile].boundary, psv_[tile].stencil, c, classes_);
  }
}

void HierarchicalPass::stage2(const PreparedVolume& volume, ShadowPassTarget& target) {
  Counters& c = target.counters;
  const DepthBounds* bounds = depth_bounds_ ? &volume.bounds : nullptr;
  TileSelection& selection = target.selection;
  std::uint8_t* const full_shadow = hstencil_.full_shadow.data();
  // The `first` bit: a tile's first visit in Stage 2 takes its FS bit from Smin. Every
  // classified tile has a visit, and nothing before it changes that tile's Smin, so all
  // first visits can be taken up front, in one pass without a branch per visit.
  for (std::int32_t tile : touched_list_) {
    full_shadow[tile] = hstencil_.smin[tile] > kStencilClear;
    c.tiles_fs_skipped += full_shadow[tile];
  }
  c.psv_writes += touched_list_.size();
  c.psv_reads += visits_.size();
  const PsvEntry* const psv = psv_.data();
  std::uint64_t zculled = 0;
  // Visits come grouped by triangle, in submission order.
  for (std::size_t begin = 0; begin < visits_.size();) {
    const std::uint32_t triangle = visits_[begin].triangle;
    const RasterTriangle& t = volume.triangles[triangle];
    selection.clear();
    std::size_t end = begin;
    for (; end < visits_.size() && visits_[end].triangle == triangle; ++end) {
      const TileVisit& v = visits_[end];
      const std::int32_t tile = v.tile;
      const PsvEntry& e = psv[tile];
      if (full_shadow[tile]) continue;
      if (e.boundary) {
        if (zCulled(volume.method, v.relation)) {
          ++zculled;
          continue;
        }
        classes_.per_pixel[tile] = 1;
        if (!dirty_[tile]) {
          dirty_[tile] = 1;
          dirty_list_.push_back(tile);
        }
        if (v.coverage != RectCoverage::None) {
          selection.select(tile % grid_.tilesX(), tile / grid_.tilesX());
        }
      } else if (e.stencil != kStencilClear) {
        hstencil_.smin[tile] = hstencil_.smax[tile] = e.stencil;
        full_shadow[tile] = 1;
      }
    }
    // Per-pixel work of one triangle touches only its own boundary tiles, and no tile
    // decision depends on it: rasterizing after the triangle's tile loop is equivalent.
    rasterizeStencil(t, selection, volume.method, target.depth, bounds, target.stencil, c);
    begin = end;
  }
  c.triangle_tiles_zcull += zculled;
}

void HierarchicalPass::finishVolume(ShadowPassTarget& target) {
  // Smin / Smax of the tiles rasterized per pixel: the hardware updates them on the fly;
  // they are only read between volumes, so updating them at ESV is equivalent.
  for (std::int32_t tile : dirty_list_) {
    const StencilRange range = tileStencilRange(
        target.stencil, grid_.tileRect(tile % grid_.tilesX(), tile / grid_.tilesX()));
    hstencil_.smin[tile] = range.lo();
    hstencil_.smax[tile] = range.hi();
    dirty_[tile] = 0;
  }
  dirty_list_.clear();
  for (std::int32_t tile : touched_list_) touched_[tile] = 0;
  touched_list_.clear();
  for (std::int32_t block : cleared_blocks_) clear_block_done_[block] = 0;
  cleared_blocks_.clear();
}

}  // namespace hsvsim::golden
