#include "testbench/run_scoreboard.h"

#include <algorithm>

#include "golden/frame_context.h"
#include "testbench/scoreboard.h"

namespace hsvsim::testbench {
namespace {

// The first counter that differs, as "frame 3: shadow_pixels_processed golden 10, model 12".
std::string counterDifference(const golden::Frame& frame, golden::Counters expected,
                              golden::Counters actual) {
  std::vector<std::uint64_t> values;
  golden::forEachCounter(actual, [&](const char*, golden::CounterUnit, const char*,
                                     std::uint64_t& v) { values.push_back(v); });
  std::string found;
  std::size_t i = 0;
  golden::forEachCounter(
      expected, [&](const char* name, golden::CounterUnit, const char*, std::uint64_t& v) {
        if (found.empty() && values[i] != v) {
          found = "frame " + std::to_string(frame.index) + ": " + name + " golden " +
                  std::to_string(v) + ", model " + std::to_string(values[i]);
        }
        ++i;
      });
  return found;
}

}  // namespace

RunScoreboard::RunScoreboard(const std::vector<golden::Frame>& frames,
                             const std::vector<golden::Algorithm>& algorithms,
                             const config::PipelineConfig& config,
                             std::optional<std::size_t> images_at, bool progress)
    : frames_(frames),
      algorithms_(algorithms),
      config_(config),
      compare_stencil_(config.stage2.smin_smax_bits == 8 && !config.stage1.shared_sample),
      images_at_(images_at),
      verdicts_(algorithms.size()),
      progress_(progress) {}

void RunScoreboard::check(std::size_t i, golden::Algorithm alg, const modules::FrameWork& work) {
  const golden::FrameContext ctx(frames_[i]);
  const golden::FrameResult expected =
      golden::renderShadows(ctx, config::goldenOptions(config_, alg));
  AlgorithmVerdict& v = verdicts_[static_cast<std::size_t>(
      std::find(algorithms_.begin(), algorithms_.end(), alg) - algorithms_.begin())];
  ++v.frames_checked;
  const FrameCheck check = checkFrame(ctx, expected, work.result, compare_stencil_);
  if (!check.exact && v.frames_differing++ == 0) v.first_difference = check.message;
  // After a delay-stream overflow the model does more per-pixel work than golden's ideal.
  if (compare_stencil_ && work.volumes_overflowed == 0 && v.first_counter_difference.empty()) {
    v.first_counter_difference =
        counterDifference(frames_[i], expected.counters, work.result.counters);
  }
  ++checked_;
  const std::size_t total = frames_.size() * algorithms_.size();
  progress_.update("frame " + std::to_string(checked_ / algorithms_.size()) + " of " +
                       std::to_string(frames_.size()),
                   static_cast<double>(checked_) / static_cast<double>(total));
  if (images_at_ && i == *images_at_) image_results_.push_back(work.result);
}

}  // namespace hsvsim::testbench
