// The TLM delay-stream controller alone, driven through its two targets by the scripted
// writer and reader of tests/support/ring_bench.h, in both timing modes.

#include <memory>

#include <gtest/gtest.h>

#include "modules/delay_stream.h"
#include "support/ring_bench.h"

namespace hsvsim::modules {
namespace {

std::unique_ptr<DelayStreamController> tlmStream(const config::PipelineConfig& c,
                                                 const FrameLayout& layout) {
  return std::make_unique<DelayStream>("delay_stream", layout, c.delay_stream.outstanding,
                                       c.pipeline.timing);
}

TEST(DelayStream, EntriesComeBackInOrderAcrossTheRingEnd) {
  test::entriesComeBackInOrderAcrossTheRingEnd("lt", tlmStream);
}

TEST(DelayStream, EntriesComeBackInOrderAcrossTheRingEndApproximatelyTimed) {
  test::entriesComeBackInOrderAcrossTheRingEnd("at", tlmStream);
}

TEST(DelayStream, EntriesWaitForTheClassification) {
  test::entriesWaitForTheClassification("lt", tlmStream);
}

TEST(DelayStream, EntriesWaitForTheClassificationApproximatelyTimed) {
  test::entriesWaitForTheClassification("at", tlmStream);
}

}  // namespace
}  // namespace hsvsim::modules
