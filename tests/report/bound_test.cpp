// What bound a run, as the report says it, on a synthetic fill-bound frame: 40 large
// casters on a 128x128 frame (256 tiles: 32 kB of compressed depth, 16 kB of stencil),
// where the 16 kB Z and stencil caches serve about three reads in four, so that Stage 2's
// per-pixel work sets the pace: fill at the default configuration; bandwidth on
// one slow DRAM channel; memory latency when every unit keeps one request in flight. Both
// timing modes.
//
// Why not a full-size frame (docs/hardware.md, "Timing"): BF moves 4 bytes per
// processed pixel when its tiles are not in the caches (2 of compressed depth, a stencil
// read and write), and 16 pixels a clock at 412 MHz then need 26 GB/s, more than
// ddr-2004's 23.4: at 1280x1024 with casters much larger than the caches, BF is bound by
// bandwidth, not fill.

#include <gtest/gtest.h>

#include "report/tlm_report.h"
#include "stimuli/procedural_stream.h"
#include "support/systemc_test_main.h"
#include "testbench/tlm_run.h"

namespace hsvsim::report {
namespace {

golden::Frame fillBoundFrame() {
  return stimuli::makeProceduralFrame(stimuli::largeCasterOptions(128, 128, 40));
}

enum class Setting { Default, OneSlowChannel, OneRequestInFlight };

struct BoundCase {
  Setting setting;
  std::string timing;
  std::string expected;
};

void PrintTo(const BoundCase& c, std::ostream* os) {
  *os << c.expected << ", " << c.timing;
}

config::PipelineConfig configFor(const BoundCase& c) {
  config::PipelineConfig config;
  config.pipeline.timing = *config::timingModeNamed(c.timing);
  if (c.setting == Setting::OneSlowChannel) {
    config.memory.dram.channels = 1;
    config.memory.dram.clock_mhz = 50.0;  // a seventh of ddr-2004's 365 MHz
  }
  if (c.setting == Setting::OneRequestInFlight) {
    config.z.outstanding = config.stage1.outstanding = config.stage2.outstanding = 1;
    config.lighting.outstanding = config.delay_stream.outstanding = 1;
    config.stage2.prefetch_tiles = config.lighting.prefetch_tiles = 1;
    config.stage1.prefetch_lines = 0;
  }
  return config;
}

class Bound : public testing::TestWithParam<BoundCase> {};

TEST_P(Bound, TheReportNamesWhatBoundTheFrame) {
  const config::PipelineConfig config = configFor(GetParam());
  const std::vector<golden::Frame> frames{fillBoundFrame()};
  const TlmRun run = testbench::runTlmModel(frames, {golden::Algorithm::BruteForce}, config);
  ASSERT_TRUE(run.completed) << run.failure;
  TlmReportInput in;
  in.config = &config;
  in.run = &run;
  const RunBound bound = boundOf(in, 0);
  EXPECT_EQ(bound.kind, GetParam().expected) << bound.text();
}

std::vector<BoundCase> cases() {
  std::vector<BoundCase> c;
  for (const char* timing : {"lt", "at"}) {
    c.push_back({Setting::Default, timing, "fill"});
    c.push_back({Setting::OneSlowChannel, timing, "bandwidth"});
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
}  // namespace hsvsim::report
