// Stage 1 alone, per volume: the PSV entries it leaves in memory (stencil, boundary bit,
// `first` set) equal the golden Stage 1's for every tile the golden model classified, its
// counters equal golden's, the delay stream holds exactly the encoded triangles, and BSV /
// ESV go to Stage 2 directly. Z-fail and Z-pass volumes, with and without depth bounds.

#include <gtest/gtest.h>

#include "golden/delay_stream_encoder.h"
#include "golden/frame_context.h"
#include "golden/hierarchical_pass.h"
#include "modules/psv_pool.h"
#include "modules/stage1.h"
#include "support/scripted_initiator.h"
#include "support/test_frames.h"
#include "support/unit_bench.h"

namespace hsvsim::modules {
namespace {

void checkStage1(bool depth_bounds) {
  const golden::Frame frame = test::randomFrame(33, 192, 160);
  const golden::FrameContext ctx(frame);
  config::PipelineConfig config;
  config.memory.psv_buffers = static_cast<std::uint32_t>(frame.volumes.size());
  test::UnitBench bench("bench", config, frame.width, frame.height);
  PsvPool pool("psv_pool", config.memory.psv_buffers, bench.config.pipeline.timing);
  DelayStream stream("delay_stream", bench.layout, bench.config.delay_stream.outstanding,
                     bench.config.pipeline.timing);
  Stage1 stage1("stage1", bench.config, bench.layout, depth_bounds, pool);
  stage1.input(bench.to_unit);
  stage1.markers(bench.from_unit);
  stage1.stream_port.socket.bind(stream.writer.socket);
  stage1.pool_port.socket.bind(pool.lock.socket);
  test::ScriptedInitiator stage2("stage2", [](test::ScriptedInitiator&) {});  // reads nothing
  stage2.socket.bind(stream.reader.socket);
  test::ScriptedInitiator releases("releases", [](test::ScriptedInitiator&) {});
  releases.socket.bind(pool.release.socket);
  for (MemoryPort* p : {&stage1.memory_port, &stream.write_port, &stream.read_port}) {
    p->socket.bind(bench.memory.interconnect().target_socket);
  }
  auto work = std::make_shared<FrameWork>(frame, config.frame.tile_size);
  work->tile_depth = golden::computeTileDepthRange(ctx.depth, work->grid);
  bench.script.push_back(Token{TokenKind::FrameBegin, work, nullptr, 0});
  const auto volumes = bench.scriptVolumes(work, ctx);
  sc_core::sc_start();

  // Golden Stage 1 volume by volume, against the entries in each volume's PSV buffer.
  golden::StencilBuffer stencil(frame.width, frame.height);
  golden::Counters counters;
  golden::TileSelection selection(work->grid.tilesX(), work->grid.tilesY(), work->grid.tileSize());
  golden::ShadowPassTarget target{ctx.depth, work->tile_depth, work->grid,
                                  stencil,   counters,         selection};
  golden::HierarchicalPass pass(work->grid, depth_bounds);
  golden::DelayStreamEncoder encoder;
  std::uint64_t stream_bytes = 0, compared = 0;
  double classified = -1;
  for (const mem::Statistic& s : stream.statistics()) {
    if (s.name == "volumes_classified") classified = s.value;
  }
  EXPECT_EQ(classified, static_cast<double>(frame.volumes.size()));
  for (std::size_t v = 0; v < frame.volumes.size(); ++v) {
    pass.stage1(ctx.volumes[v], target);
    for (std::int32_t tile = 0; tile < work->grid.tileCount(); ++tile) {
      if (!pass.classified(tile)) continue;
      std::uint8_t e[kPsvEntryBytes];
      bench.debug.peek(bench.layout.psvEntry(volumes[v]->psv_buffer, tile), e, kPsvEntryBytes);
      const auto& g = pass.psvEntry(tile);
      EXPECT_EQ(e[0], g.stencil) << "volume " << v << " tile " << tile;
      EXPECT_EQ((e[1] & bench.layout.boundaryBit(tile)) != 0, g.boundary)
          << "volume " << v << " tile " << tile;
      EXPECT_TRUE(e[1] & bench.layout.firstBit(tile));
      ++compared;
    }
    pass.finishVolume(target);
    stream_bytes += encoder.encodeVolumeStart(frame.volumes[v].method);
    for (const golden::ClipTriangle& t : frame.volumes[v].triangles) {
      stream_bytes += encoder.encodeTriangle(t);
    }
  }
  EXPECT_GT(compared, 0u);
  const golden::Counters& c = work->counters;
  EXPECT_EQ(c.triangle_tiles_visited, counters.triangle_tiles_visited);
  EXPECT_EQ(c.triangle_tiles_bounds_rejected, counters.triangle_tiles_bounds_rejected);
  EXPECT_EQ(c.psv_reads, counters.psv_reads);
  EXPECT_EQ(c.psv_writes, counters.psv_writes);
  EXPECT_EQ(c.psv_clears, counters.psv_clears);
  EXPECT_EQ(c.tiles_boundary, counters.tiles_boundary);
  EXPECT_EQ(c.tiles_lit, counters.tiles_lit);
  EXPECT_EQ(c.tiles_shadow, counters.tiles_shadow);
  EXPECT_EQ(c.delay_stream_bytes_written, stream_bytes);
  EXPECT_EQ(stream.occupancy(), stream_bytes);
  // Markers: frame begin, then BSV and ESV of each volume.
  ASSERT_EQ(bench.received.size(), 1 + 2 * frame.volumes.size());
  EXPECT_EQ(bench.received[0].kind, TokenKind::FrameBegin);
  for (std::size_t v = 0; v < frame.volumes.size(); ++v) {
    EXPECT_EQ(bench.received[1 + 2 * v].kind, TokenKind::VolumeBegin);
    EXPECT_EQ(bench.received[2 + 2 * v].kind, TokenKind::VolumeEnd);
    EXPECT_EQ(bench.received[2 + 2 * v].volume, volumes[v]);
  }
}

TEST(Stage1, EntriesMatchGoldenStage1) {
  checkStage1(false);
}

TEST(Stage1, EntriesMatchGoldenStage1WithDepthBounds) {
  checkStage1(true);
}

}  // namespace
}  // namespace hsvsim::modules
