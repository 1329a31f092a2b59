// The lighting unit alone: from a stencil buffer in memory (and, for H, Smin / Smax on
// chip) it produces the golden model's resolved stencil, shadow mask and lighting-pass
// counters, reads only the tiles it must, and hands the frame back.

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/hierarchical_pass.h"
#include "golden/shadow_renderer.h"
#include "modules/lighting_unit.h"
#include "support/test_frames.h"
#include "support/unit_bench.h"

namespace hsvsim::modules {
namespace {

class LightingBench : public test::UnitBench {
 public:
  sc_core::sc_fifo<std::shared_ptr<FrameWork>> done{"done", 1};
  std::shared_ptr<FrameWork> finished;
  using test::UnitBench::UnitBench;
  void collect() { finished = done.read(); }
};

void checkLighting(golden::Algorithm algorithm) {
  const golden::Frame frame = test::randomFrame(55, 144, 112);
  const golden::FrameContext ctx(frame);
  config::PipelineConfig config;
  LightingBench bench("bench", config, frame.width, frame.height);
  LightingUnit lighting("lighting", bench.config, bench.layout, algorithm,
                        [&](sc_core::sc_time& d) { bench.memory.flushCaches(d); });
  lighting.input(bench.to_unit);
  lighting.done(bench.done);
  lighting.memory_port.socket.bind(bench.memory.interconnect().target_socket);
  sc_core::sc_spawn([&] { bench.collect(); });

  // The shadow pass's end state, from the golden passes.
  auto work = std::make_shared<FrameWork>(frame, config.frame.tile_size);
  const golden::TileGrid& grid = work->grid;
  const golden::TileDepthRange range = golden::computeTileDepthRange(ctx.depth, grid);
  golden::StencilBuffer stencil(frame.width, frame.height);
  golden::Counters counters;
  golden::TileSelection selection(grid.tilesX(), grid.tilesY(), grid.tileSize());
  golden::ShadowPassTarget target{ctx.depth, range, grid, stencil, counters, selection};
  golden::HierarchicalPass pass(grid, golden::usesDepthBounds(algorithm));
  if (golden::isHierarchical(algorithm)) {
    for (const auto& v : ctx.volumes) pass.renderVolume(v, target);
    work->hstencil = pass.stencil();
  } else {
    stencil = golden::renderShadows(ctx, config::goldenOptions(config, algorithm)).stencil;
  }
  bench.prepare = [&] {
    for (std::int32_t tile = 0; tile < grid.tileCount(); ++tile) {
      std::vector<float> depth(bench.layout.tilePixels(), 1.0f);
      std::vector<std::uint8_t> s(bench.layout.tilePixels(), 0);
      forEachTilePixel(grid, tile, [&](std::int32_t px, std::int32_t py, std::int32_t o) {
        depth[o] = ctx.depth.at(px, py);
        s[o] = stencil.at(px, py);
      });
      bench.debug.poke(bench.layout.depthTile(tile), depth.data(),
                       static_cast<std::uint32_t>(depth.size() * sizeof(float)));
      bench.debug.poke(bench.layout.stencilTile(tile), s.data(),
                       static_cast<std::uint32_t>(s.size()));
    }
  };
  bench.script.push_back(Token{TokenKind::FrameEnd, work, nullptr, 0});
  sc_core::sc_start();

  ASSERT_EQ(bench.finished, work);
  const golden::FrameResult expected =
      golden::renderShadows(ctx, config::goldenOptions(config, algorithm));
  EXPECT_EQ(work->result.stencil.value, expected.stencil.value);
  EXPECT_EQ(work->result.shadow_mask, expected.shadow_mask);
  const golden::Counters& c = work->result.counters;
  EXPECT_GT(expected.counters.shadowed_pixels, 0u);
  EXPECT_EQ(c.lighting_pixels, expected.counters.lighting_pixels);
  EXPECT_EQ(c.lighting_stencil_reads, expected.counters.lighting_stencil_reads);
  EXPECT_EQ(c.lighting_tiles_uniform, expected.counters.lighting_tiles_uniform);
  EXPECT_EQ(c.shadowed_pixels, expected.counters.shadowed_pixels);
  // Tiles are read only where the shadow term needs the stencil.
  double tiles_read = 0;
  for (const mem::Statistic& s : lighting.statistics()) {
    if (s.name == "stencil_tiles_read") tiles_read = s.value;
  }
  if (golden::isHierarchical(algorithm)) {
    EXPECT_LT(tiles_read, grid.tileCount() - static_cast<double>(c.lighting_tiles_uniform) + 1);
  } else {
    EXPECT_GT(tiles_read, 0);
  }
}

TEST(LightingUnit, BruteForceMatchesGolden) {
  checkLighting(golden::Algorithm::BruteForce);
}

TEST(LightingUnit, HierarchicalMatchesGolden) {
  checkLighting(golden::Algorithm::Hierarchical);
}

}  // namespace
}  // namespace hsvsim::modules
