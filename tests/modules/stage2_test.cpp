// Stage 2 alone for BF and DB (Stage 1 bypassed): fed set-up volumes with the depth in
// memory and zmin / zmax on chip, the stencil it leaves in memory and its per-pixel
// counters equal the golden model's (DB with either depth-bounds test; BF and DB reading
// depth only where zmin / zmax leave the test open); it hands FrameEnd on to the lighting
// pass.

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "modules/stage2.h"
#include "support/test_frames.h"
#include "support/unit_bench.h"

namespace hsvsim::modules {
namespace {

void checkStage2(golden::Algorithm algorithm,
                 golden::DepthBoundsTest depth_bounds_test = golden::DepthBoundsTest::Tile,
                 config::DepthReads depth_reads = config::DepthReads::All) {
  const golden::Frame frame = test::randomFrame(44, 176, 144);
  const golden::FrameContext ctx(frame);
  config::PipelineConfig config;
  config.stage2.depth_bounds_test = depth_bounds_test;
  config.stage2.depth_reads = depth_reads;
  test::UnitBench bench("bench", config, frame.width, frame.height);
  Stage2 stage2("stage2", bench.config, bench.layout, algorithm, nullptr);
  stage2.input(bench.to_unit);
  stage2.output(bench.from_unit);
  stage2.memory_port.socket.bind(bench.memory.interconnect().target_socket);
  auto work = std::make_shared<FrameWork>(frame, config.frame.tile_size);
  work->tile_depth = golden::computeTileDepthRange(ctx.depth, work->grid);
  // The depth the Z unit would have written, in memory layout.
  bench.prepare = [&] {
    for (std::int32_t tile = 0; tile < work->grid.tileCount(); ++tile) {
      std::vector<float> values(bench.layout.tilePixels(), 1.0f);
      forEachTilePixel(work->grid, tile, [&](std::int32_t px, std::int32_t py, std::int32_t o) {
        values[o] = ctx.depth.at(px, py);
      });
      bench.debug.poke(bench.layout.depthTile(tile), values.data(),
                       static_cast<std::uint32_t>(values.size() * sizeof(float)));
    }
  };
  bench.script.push_back(Token{TokenKind::FrameBegin, work, nullptr, 0});
  bench.scriptVolumes(work, ctx);
  bench.script.push_back(Token{TokenKind::FrameEnd, work, nullptr, 0});
  sc_core::sc_start();

  ASSERT_EQ(bench.received.size(), 1u);
  EXPECT_EQ(bench.received[0].kind, TokenKind::FrameEnd);
  const golden::FrameResult expected =
      golden::renderShadows(ctx, config::goldenOptions(config, algorithm));
  std::uint64_t differing = 0;
  for (std::int32_t tile = 0; tile < work->grid.tileCount(); ++tile) {
    std::vector<std::uint8_t> values(bench.layout.tilePixels());
    bench.debug.peek(bench.layout.stencilTile(tile), values.data(),
                     static_cast<std::uint32_t>(values.size()));
    forEachTilePixel(work->grid, tile, [&](std::int32_t px, std::int32_t py, std::int32_t o) {
      differing += values[o] != expected.stencil.at(px, py);
    });
  }
  EXPECT_EQ(differing, 0u);
  const golden::Counters& c = work->counters;
  const golden::Counters& g = expected.counters;
  EXPECT_GT(g.shadow_pixels_processed, 0u);
  EXPECT_EQ(c.shadow_pixels_processed, g.shadow_pixels_processed);
  EXPECT_EQ(c.shadow_z_reads, g.shadow_z_reads);
  EXPECT_EQ(c.shadow_stencil_reads, g.shadow_stencil_reads);
  EXPECT_EQ(c.shadow_stencil_writes, g.shadow_stencil_writes);
  EXPECT_EQ(c.shadow_pixels_bounds_rejected, g.shadow_pixels_bounds_rejected);
  EXPECT_EQ(c.triangle_tiles_visited, g.triangle_tiles_visited);
  EXPECT_EQ(c.triangle_tiles_zcull, g.triangle_tiles_zcull);
  EXPECT_EQ(c.triangle_tiles_bounds_rejected, g.triangle_tiles_bounds_rejected);
  EXPECT_GT(bench.memory.dram().bytesRead(mem::TrafficClass::Depth), 0u);
}

TEST(Stage2, BruteForceStencilMatchesGolden) {
  checkStage2(golden::Algorithm::BruteForce);
}

TEST(Stage2, DepthBoundsStencilMatchesGolden) {
  checkStage2(golden::Algorithm::DepthBounds);
}

TEST(Stage2, DepthBoundsPixelTestStencilMatchesGolden) {
  checkStage2(golden::Algorithm::DepthBounds, golden::DepthBoundsTest::Pixel);
}

// stage2.depth_reads=undecided: the same stencil and counters (the fewer depth bytes it
// reads are checked from the command line, RunCli.UndecidedDepthReads...).
TEST(Stage2, UndecidedDepthReadsKeepBruteForceExact) {
  checkStage2(golden::Algorithm::BruteForce, golden::DepthBoundsTest::Tile,
              config::DepthReads::Undecided);
}

TEST(Stage2, UndecidedDepthReadsKeepDepthBoundsExact) {
  checkStage2(golden::Algorithm::DepthBounds, golden::DepthBoundsTest::Tile,
              config::DepthReads::Undecided);
}

}  // namespace
}  // namespace hsvsim::modules
