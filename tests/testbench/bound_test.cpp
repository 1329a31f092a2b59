// What bound a run, as the report says it, on a synthetic fill-bound frame (eight large
// casters, few triangles): by bandwidth on one slow DRAM channel (approximately timed), by
// memory latency when every unit keeps one request in flight (both modes).
//
// Not yet (issue 13, docs/hardware.md "Timing"): at the default configuration the frame
// should be bound by fill, and loosely timed on one slow channel by bandwidth. Stage 2
// reads a triangle's tiles ahead of its pixel work but not the next triangle's, so each
// triangle's first tiles wait a full memory latency: the frame reports memory latency
// (stage2 computing 15%, waiting for read data 48%), and on the slow channel the
// loosely-timed bus stays at 49% busy, under the report's 50% for bandwidth.

#include <gtest/gtest.h>

#include "stimuli/procedural_stream.h"
#include "support/systemc_test_main.h"
#include "testbench/tlm_report.h"
#include "testbench/tlm_run.h"

namespace hsvsim::testbench {
namespace {

golden::Frame fillBoundFrame() {
  stimuli::ProceduralOptions o = stimuli::benchmarkStreamOptions(0);
  o.casters = 8;
  o.caster_sides_max = 6;
  o.caster_radius_scale = 3.0f;
  return stimuli::makeProceduralFrame(o);
}

enum class Setting { OneSlowChannel, OneRequestInFlight };

struct BoundCase {
  Setting setting;
  std::string timing;
  std::string expected;
};

void PrintTo(const BoundCase& c, std::ostream* os) {
  *os << c.expected << ", " << c.timing;
}

hw::PipelineConfig configFor(const BoundCase& c) {
  hw::PipelineConfig config;
  config.timing = c.timing;
  if (c.setting == Setting::OneSlowChannel) {
    config.memory.dram.channels = 1;
    config.memory.dram.clock_mhz = 50.0;  // a seventh of ddr-2004's 365 MHz
  }
  if (c.setting == Setting::OneRequestInFlight) {
    config.z_outstanding = config.stage1_outstanding = config.stage2_outstanding = 1;
    config.lighting_outstanding = config.delay_stream_outstanding = 1;
    config.stage2_prefetch_tiles = config.lighting_prefetch_tiles = 1;
  }
  return config;
}

class Bound : public testing::TestWithParam<BoundCase> {};

TEST_P(Bound, TheReportNamesWhatBoundTheFrame) {
  const hw::PipelineConfig config = configFor(GetParam());
  const std::vector<golden::Frame> frames{fillBoundFrame()};
  const TlmRun run = runTlmModel(frames, {golden::Algorithm::BruteForce}, config);
  ASSERT_TRUE(run.completed) << run.failure;
  TlmReportInput in;
  in.config = &config;
  in.run = &run;
  const RunBound bound = boundOf(in, 0);
  EXPECT_EQ(bound.kind, GetParam().expected) << bound.text();
}

std::vector<BoundCase> cases() {
  std::vector<BoundCase> c;
  c.push_back({Setting::OneSlowChannel, "at", "bandwidth"});
  for (const char* timing : {"lt", "at"}) {
    c.push_back({Setting::OneRequestInFlight, timing, "memory latency"});
  }
  return c;
}

INSTANTIATE_TEST_SUITE_P(FillBoundFrame, Bound, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<BoundCase>& p) {
                           std::string name = p.param.expected + "_" + p.param.timing;
                           for (char& ch : name) {
                             if (ch == ' ') ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace hsvsim::testbench
