#include "support/pipeline_check.h"

#include <gtest/gtest.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "testbench/scoreboard.h"

namespace hsvsim::test {

testbench::TlmRun runAndCheckAgainstGolden(const std::vector<golden::Frame>& frames,
                                           const config::PipelineConfig& config,
                                           bool compare_counters, bool compare_stencil,
                                           const std::vector<golden::Algorithm>& algorithms,
                                           bool protocol_checks) {
  config::PipelineConfig checked_config = config;
  checked_config.pipeline.timing = *config::timingModeNamed(testTimingMode());
  checked_config.pipeline.protocol_checks = protocol_checks;
  std::uint64_t checked = 0;
  testbench::TlmRun run = testbench::runTlmModel(
      frames, algorithms, checked_config,
      [&](std::size_t i, golden::Algorithm alg, const modules::FrameWork& work) {
        const golden::FrameContext ctx(frames[i]);
        const golden::FrameResult expected = golden::renderShadows(ctx, goldenOptions(config, alg));
        const testbench::FrameCheck check =
            testbench::checkFrame(ctx, expected, work.result, compare_stencil);
        EXPECT_TRUE(check.exact) << check.message;
        ++checked;
        // A delay-stream overflow is a degraded mode: more per-pixel work than golden's
        // ideal, by design (paper Section 4.3.1).
        if (!compare_counters || work.volumes_overflowed > 0) return;
        std::vector<std::uint64_t> actual;
        golden::Counters act = work.result.counters, exp = expected.counters;
        golden::forEachCounter(act, [&](const char*, golden::CounterUnit, const char*,
                                        std::uint64_t& v) { actual.push_back(v); });
        std::size_t k = 0;
        golden::forEachCounter(
            exp, [&](const char* name, golden::CounterUnit, const char*, std::uint64_t& v) {
              EXPECT_EQ(actual[k++], v) << "frame " << frames[i].index << " "
                                        << golden::algorithmLabel(alg) << " counter " << name;
            });
      });
  if (run.completed) {
    EXPECT_EQ(checked, frames.size() * algorithms.size());
  }
  return run;
}

std::uint64_t dramBytes(const testbench::TlmAlgorithmRun& run, mem::TrafficClass traffic) {
  const auto c = static_cast<std::size_t>(traffic);
  std::uint64_t bytes = 0;
  for (const testbench::TlmFrame& f : run.frames) bytes += f.dram_read[c] + f.dram_written[c];
  return bytes;
}

double statistic(const testbench::TlmRun& run, const std::string& module, const std::string& name) {
  const std::size_t dot = module.find('.');
  for (const testbench::TlmAlgorithmRun& a : run.algorithms) {
    if (golden::algorithmKey(a.algorithm) == module.substr(0, dot)) {
      return testbench::runStatistic(a, module.substr(dot + 1), name);
    }
  }
  return 0.0;
}

}  // namespace hsvsim::test
