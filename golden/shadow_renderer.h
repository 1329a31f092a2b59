#pragma once
// Renders the shadow mask of a frame with one algorithm: shadow pass over every volume,
// then the lighting pass that reads the shadow terms back.

#include <cstdint>
#include <vector>

#include "golden/algorithm.h"
#include "golden/counters.h"
#include "golden/delay_stream_encoder.h"
#include "golden/depth_bounds_test.h"
#include "golden/frame_context.h"
#include "golden/stencil_rasterizer.h"
#include "golden/tile_classification.h"
#include "golden/tile_grid.h"

namespace hsvsim::golden {

struct RenderOptions {
  Algorithm algorithm = Algorithm::BruteForce;
  std::uint32_t tile_size = 8;
  std::uint32_t clear_block_pixels = kDefaultClearBlockPixels;          // H and H+DB
  DepthBoundsTest depth_bounds_test = DepthBoundsTest::Tile;            // DB
  std::uint32_t delay_stream_history = VertexHistory::kDefaultEntries;  // H and H+DB
};

struct FrameResult {
  RenderOptions options;
  std::uint32_t width = 0, height = 0;
  StencilBuffer stencil{0, 0};            // resolved: Smin where a tile is uniform (H)
  std::vector<std::uint8_t> shadow_mask;  // 1 where in shadow and depth < 1; row 0 bottom
  Counters counters;
  TileClassification tiles;  // filled by H and H+DB
};

FrameResult renderShadows(const FrameContext& ctx, const RenderOptions& options);

}  // namespace hsvsim::golden
