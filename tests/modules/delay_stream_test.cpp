// The TLM delay-stream controller alone, driven through its two targets by the scripted
// writer and reader of tests/support/ring_bench.h, in both timing modes.

#include <memory>

#include <gtest/gtest.h>

#include "support/ring_bench.h"

namespace hsvsim::modules {
namespace {

// The unit as the scripts' factory makes it.
const test::StreamFactory kTlmStream = [](const config::PipelineConfig& c,
                                          const FrameLayout& layout) {
  return test::tlmStream(c, layout);
};

TEST(DelayStream, EntriesComeBackInOrderAcrossTheRingEnd) {
  test::entriesComeBackInOrderAcrossTheRingEnd("lt", kTlmStream);
}

TEST(DelayStream, EntriesComeBackInOrderAcrossTheRingEndApproximatelyTimed) {
  test::entriesComeBackInOrderAcrossTheRingEnd("at", kTlmStream);
}

TEST(DelayStream, EntriesWaitForTheClassification) {
  test::entriesWaitForTheClassification("lt", kTlmStream);
}

TEST(DelayStream, EntriesWaitForTheClassificationApproximatelyTimed) {
  test::entriesWaitForTheClassification("at", kTlmStream);
}

}  // namespace
}  // namespace hsvsim::modules
