// Every RTL block in the pipeline (rtl.all=true) with the test frames the TLM pipeline is
// checked on (tests/modules/pipeline_degraded_test.cpp): bit-exact against the golden model,
// stencil, shadow mask and counters, in this executable's timing mode, by default and with
// each degraded setting the TLM tests use; and the RTL's statistics say it ran.

#include <gtest/gtest.h>

#include "support/pipeline_check.h"
#include "support/test_frames.h"

namespace hsvsim::test {
namespace {

std::vector<golden::Frame> frames() {
  return knightsAndRandomFrames(104);
}

const std::vector<golden::Algorithm> kHierarchical{golden::Algorithm::Hierarchical,
                                                   golden::Algorithm::HierarchicalBounds};

config::PipelineConfig allRtl() {
  config::PipelineConfig c;
  c.rtl.all = true;
  return c;
}

void expectExact(const config::PipelineConfig& c) {
  const testbench::TlmRun run = runAndCheckAgainstGolden(frames(), c, true, true, kHierarchical);
  ASSERT_TRUE(run.completed) << run.failure;
  for (const char* key : {"h", "hdb"}) {
    EXPECT_GT(statistic(run, std::string(key) + ".psv_pool", "locks"), 0) << key;
  }
}

TEST(RtlPipeline, EveryBlockIsExactByDefault) {
  expectExact(allRtl());
}

TEST(RtlPipeline, EveryBlockIsExactWithATinyDelayStream) {
  config::PipelineConfig c = allRtl();
  c.memory.delay_stream_bytes = 1024;
  expectExact(c);
}

TEST(RtlPipeline, EveryBlockIsExactWithOnePsvBuffer) {
  config::PipelineConfig c = allRtl();
  c.memory.psv_buffers = 1;
  expectExact(c);
}

TEST(RtlPipeline, EveryBlockIsExactWithTinyCachesAndLines) {
  config::PipelineConfig c = allRtl();
  c.memory.delay_stream_bytes = 1024;
  c.memory.caches.psv.size_bytes = 64;
  c.memory.caches.psv.ways = 1;
  c.memory.caches.psv.line_bytes = 4;
  expectExact(c);
}

TEST(RtlPipeline, EveryBlockIsExactWithOneBitSminSmaxAndLargeClearBlocks) {
  config::PipelineConfig c = allRtl();
  c.stage2.smin_smax_bits = 1;
  c.stage1.clear_block_pixels = 128;
  expectExact(c);
}

}  // namespace
}  // namespace hsvsim::test
