// The Z unit alone: the depth it leaves in memory and the zmin / zmax it keeps on chip
// equal the golden model's, its memory traffic is one compressed write per tile, and it
// passes every token on in order.

#include <gtest/gtest.h>

#include "golden/depth_buffer.h"
#include "modules/depth_snapshot.h"
#include "modules/z_unit.h"
#include "support/test_frames.h"
#include "support/unit_bench.h"

namespace hsvsim::modules {
namespace {

TEST(ZUnit, DepthAndTileRangesMatchGoldenInMemoryAndOnChip) {
  const golden::Frame frame = test::randomFrame(7, 200, 120);
  config::PipelineConfig config;
  config.frame.tile_size = 16;
  test::UnitBench bench("bench", config, frame.width, frame.height);
  ZUnit z("z_unit", bench.config, bench.layout);
  z.input(bench.to_unit);
  z.output(bench.from_unit);
  z.memory_port.socket.bind(bench.memory.interconnect().target_socket);
  auto work = std::make_shared<FrameWork>(frame, config.frame.tile_size);
  bench.script = {Token{TokenKind::FrameBegin, work, nullptr, 0},
                  Token{TokenKind::FrameEnd, work, nullptr, 0}};
  sc_core::sc_start();

  ASSERT_EQ(bench.received.size(), 2u);
  EXPECT_EQ(bench.received[0].kind, TokenKind::FrameBegin);
  EXPECT_EQ(bench.received[1].kind, TokenKind::FrameEnd);
  const golden::DepthBuffer expected = golden::renderDepthPrepass(frame);
  golden::DepthBuffer actual(frame.width, frame.height);
  std::vector<float> scratch;
  readDepthBuffer(bench.debug, bench.layout, actual, scratch);
  EXPECT_EQ(actual.data(), expected.data());
  const golden::TileDepthRange range = golden::computeTileDepthRange(expected, work->grid);
  EXPECT_EQ(work->tile_depth.zmin, range.zmin);
  EXPECT_EQ(work->tile_depth.zmax, range.zmax);
  EXPECT_EQ(work->counters.occluder_triangles, frame.occluders.size());
  EXPECT_GT(work->times.prepass_end, work->times.begin);

  // 16x16 tiles of float32 at 50% compression: 512 bytes per tile, written back at flush.
  sc_core::sc_time delay;
  bench.memory.flushCaches(delay);
  EXPECT_EQ(z.compressedTileBytes(), 512u);
  EXPECT_EQ(bench.memory.dram().bytesWritten(mem::TrafficClass::DepthPrepass),
            std::uint64_t{512} * work->grid.tileCount());
}

}  // namespace
}  // namespace hsvsim::modules
