// The setup unit alone: each volume comes out as BSV, one token per input triangle and ESV,
// set up exactly as the golden model sets it up; frame markers pass through in order.

#include <gtest/gtest.h>

#include "golden/prepared_volume.h"
#include "golden/triangle_setup.h"
#include "modules/setup_unit.h"
#include "support/test_frames.h"
#include "support/unit_bench.h"

namespace hsvsim::modules {
namespace {

TEST(SetupUnit, EmitsEachVolumeSetUpAsGoldenDoes) {
  const golden::Frame frame = test::randomFrame(21, 160, 128);
  ASSERT_GE(frame.volumes.size(), 2u);
  test::UnitBench bench("bench", config::PipelineConfig{}, frame.width, frame.height);
  SetupUnit setup("setup", bench.config);
  setup.input(bench.to_unit);
  setup.output(bench.from_unit);
  setup.memory_port.socket.bind(bench.memory.interconnect().target_socket);
  auto work = std::make_shared<FrameWork>(frame, 8);
  bench.script.push_back(Token{TokenKind::FrameBegin, work, nullptr, 0});
  std::vector<std::shared_ptr<VolumeWork>> volumes;
  for (const golden::ShadowVolume& v : frame.volumes) {
    volumes.push_back(std::make_shared<VolumeWork>());
    volumes.back()->source = &v;
    bench.script.push_back(Token{TokenKind::Volume, work, volumes.back(), 0});
  }
  bench.script.push_back(Token{TokenKind::FrameEnd, work, nullptr, 0});
  sc_core::sc_start();

  std::size_t at = 0;
  const auto& out = bench.received;
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[at++].kind, TokenKind::FrameBegin);
  const golden::TriangleSetup reference(frame.width, frame.height);
  std::uint64_t setup_triangles = 0;
  for (std::size_t v = 0; v < frame.volumes.size(); ++v) {
    ASSERT_LT(at, out.size());
    EXPECT_EQ(out[at].kind, TokenKind::VolumeBegin);
    EXPECT_EQ(out[at++].volume, volumes[v]);
    const golden::PreparedVolume expected = golden::prepareVolume(frame.volumes[v], reference);
    const golden::PreparedVolume& actual = volumes[v]->prepared;
    EXPECT_EQ(actual.piece_begin, expected.piece_begin);
    ASSERT_EQ(actual.triangles.size(), expected.triangles.size());
    for (std::size_t t = 0; t < expected.triangles.size(); ++t) {
      EXPECT_EQ(actual.triangles[t].x, expected.triangles[t].x);
      EXPECT_EQ(actual.triangles[t].y, expected.triangles[t].y);
      EXPECT_EQ(actual.triangles[t].edge_c, expected.triangles[t].edge_c);
      EXPECT_EQ(actual.triangles[t].edge_open, expected.triangles[t].edge_open);
    }
    setup_triangles += expected.triangles.size();
    for (std::uint32_t i = 0; i < frame.volumes[v].triangles.size(); ++i) {
      ASSERT_LT(at, out.size());
      EXPECT_EQ(out[at].kind, TokenKind::Triangle);
      EXPECT_EQ(out[at++].triangle, i);
    }
    ASSERT_LT(at, out.size());
    EXPECT_EQ(out[at++].kind, TokenKind::VolumeEnd);
  }
  ASSERT_LT(at, out.size());
  EXPECT_EQ(out[at++].kind, TokenKind::FrameEnd);
  EXPECT_EQ(at, out.size());
  EXPECT_EQ(work->counters.sv_volumes, frame.volumes.size());
  EXPECT_EQ(work->counters.sv_triangles_setup, setup_triangles);
}

}  // namespace
}  // namespace hsvsim::modules
