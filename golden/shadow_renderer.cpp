#include "golden/shadow_renderer.h"

#include <algorithm>

#include "golden/brute_force_tiles.h"
#include "golden/delay_stream_encoder.h"
#include "golden/hierarchical_pass.h"
#include "golden/shade_span.h"
#include "golden/stencil_op.h"

namespace hsvsim::golden {
namespace {

// BF and DB: every (triangle, tile) pair the zmin/zmax test (and for DB with the tile test
// the depth-bounds test) cannot reject is rasterized per pixel.
void renderBruteForceVolume(const PreparedVolume& volume, bool depth_bounds, DepthBoundsTest test,
                            ShadowPassTarget& target) {
  const DepthBounds* bounds = depth_bounds ? &volume.bounds : nullptr;
  for (const RasterTriangle& t : volume.triangles) {
    selectBruteForceTiles(t, volume.method, target.grid, target.tile_depth,
                          tileLevelBounds(bounds, test), target.selection, target.counters);
    rasterizeStencil(t, target.selection, volume.method, target.depth, bounds, target.stencil,
                     target.counters);
  }
}

void countDelayStream(const Frame& frame, std::uint32_t history_entries, Counters& c) {
  DelayStreamEncoder encoder(history_entries);
  for (const ShadowVolume& v : frame.volumes) {
    std::size_t bytes = encoder.encodeVolumeStart(v.method);
    for (const ClipTriangle& t : v.triangles) bytes += encoder.encodeTriangle(t);
    c.delay_stream_bytes_written += bytes;
    c.delay_stream_bytes_read += bytes;
  }
}

// The lighting pass reads the shadow term of every pixel covered by geometry; H takes it
// from Smin / Smax where they decide it (Section 4.1.2: per-pixel stencil only in the
// boundary tiles of the combined shadow), and the resolved stencil buffer holds Smin where
// a tile is uniform.
void lightingPass(const DepthBuffer& depth, const TileGrid& grid, const HierarchicalStencil* hs,
                  FrameResult& result) {
  Counters& c = result.counters;
  result.shadow_mask.assign(std::size_t{result.width} * result.height, 0);
  auto maskRow = [&](std::int32_t py) {
    return &result.shadow_mask[static_cast<std::size_t>(py) * result.width];
  };
  if (!hs) {
    for (std::int32_t py = 0; py < grid.height(); ++py) {
      const std::uint64_t covered = shadeSpan(depth.row(py), result.stencil.row(py), maskRow(py), 0,
                                              grid.width(), c.shadowed_pixels);
      c.lighting_pixels += covered;
      c.lighting_stencil_reads += covered;
    }
    return;
  }
  // Pixel row by pixel row through each tile row, for memory order; counts per tile.
  std::vector<std::uint64_t> covered(grid.tilesX());
  std::uint64_t shadowed = 0;
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    std::fill(covered.begin(), covered.end(), 0);
    const PixelRect band = grid.tileRect(0, ty);
    for (std::int32_t py = band.y0; py < band.y1; ++py) {
      std::uint8_t* stencil_row = result.stencil.row(py);
      for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
        const std::int32_t tile = grid.tileIndex(tx, ty);
        const PixelRect r = grid.tileRect(tx, ty);
        const std::int32_t x0 = r.x0, x1 = r.x1;
        if (hs->uniform(tile)) std::fill(stencil_row + x0, stencil_row + x1, hs->smin[tile]);
        if (hs->shadowDecided(tile)) {
          covered[tx] +=
              shadeUniformSpan(depth.row(py), hs->smin[tile], maskRow(py), x0, x1, shadowed);
        } else {
          covered[tx] += shadeSpan(depth.row(py), stencil_row, maskRow(py), x0, x1, shadowed);
        }
      }
    }
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      const bool decided = hs->shadowDecided(grid.tileIndex(tx, ty));
      c.lighting_pixels += covered[tx];
      if (!decided) c.lighting_stencil_reads += covered[tx];
      if (decided && covered[tx] > 0) ++c.lighting_tiles_uniform;
    }
  }
  c.shadowed_pixels += shadowed;
}

}  // namespace

FrameResult renderShadows(const FrameContext& ctx, const RenderOptions& options) {
  const Frame& frame = ctx.frame;
  FrameResult result;
  result.options = options;
  result.width = frame.width;
  result.height = frame.height;
  result.stencil = StencilBuffer(frame.width, frame.height);
  Counters& c = result.counters;
  c.occluder_triangles = frame.occluders.size();
  c.sv_volumes = frame.volumes.size();
  for (const PreparedVolume& v : ctx.volumes) {
    c.sv_triangles += v.input_triangles;
    c.sv_triangles_setup += v.triangles.size();
  }

  const TileGrid grid(frame.width, frame.height, options.tile_size);
  const TileDepthRange tile_depth = computeTileDepthRange(ctx.depth, grid);
  TileSelection selection(grid.tilesX(), grid.tilesY(), grid.tileSize());
  ShadowPassTarget target{ctx.depth, tile_depth, grid, result.stencil, c, selection};

  if (isHierarchical(options.algorithm)) {
    HierarchicalPass pass(grid, usesDepthBounds(options.algorithm), options.clear_block_pixels);
    for (const PreparedVolume& v : ctx.volumes) pass.renderVolume(v, target);
    countDelayStream(frame, options.delay_stream_history, c);
    lightingPass(ctx.depth, grid, &pass.stencil(), result);
    result.tiles = std::move(pass.classification());
  } else {
    for (const PreparedVolume& v : ctx.volumes) {
      renderBruteForceVolume(v, usesDepthBounds(options.algorithm), options.depth_bounds_test,
                             target);
    }
    lightingPass(ctx.depth, grid, nullptr, result);
  }
  return result;
}

}  // namespace hsvsim::golden
