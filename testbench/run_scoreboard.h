#pragma once
// The scoreboard of a TLM run, called in simulation as each pipeline finishes a frame: the
// golden model renders the same frame with the same algorithm and checkFrame compares the
// two; the verdicts are kept per algorithm. The results of one chosen frame are kept for its
// images, which are written after the simulation: no file is written (nor any exception
// thrown) on a SystemC thread's stack.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/pipeline_config.h"
#include "golden/algorithm.h"
#include "golden/frame.h"
#include "golden/shadow_renderer.h"
#include "modules/pipeline_tokens.h"
#include "testbench/progress_line.h"

namespace hsvsim::testbench {

// What the scoreboard found for one algorithm over the run.
struct AlgorithmVerdict {
  std::uint64_t frames_checked = 0, frames_differing = 0;
  std::string first_difference;          // the scoreboard's message for the first, if any
  std::string first_counter_difference;  // "frame 3: shadow_pixels_processed 10 vs 12"
  bool exact() const { return frames_differing == 0; }
};

class RunScoreboard {
 public:
  // `images_at`: the position of the frame whose results are kept, if any. `progress`: a
  // progress line counts the frames checked.
  RunScoreboard(const std::vector<golden::Frame>& frames,
                const std::vector<golden::Algorithm>& algorithms,
                const config::PipelineConfig& config, std::optional<std::size_t> images_at,
                bool progress);

  // Frame `i` of the run, as `alg`'s pipeline left it.
  void check(std::size_t i, golden::Algorithm alg, const modules::FrameWork& work);
  // Ends the progress line.
  void finish() { progress_.breakLine(); }

  // False where the stencil buffer is legitimately not comparable: the 1-bit Smin / Smax
  // encoding and the shared sample point keep the shadow mask exact but not the resolved
  // stencil or the counters (docs/hardware.md).
  bool compareStencil() const { return compare_stencil_; }
  // By the index of the algorithm in the run.
  const std::vector<AlgorithmVerdict>& verdicts() const { return verdicts_; }
  // The kept frame's results, in the order the algorithms finished it.
  const std::vector<golden::FrameResult>& imageResults() const { return image_results_; }

 private:
  const std::vector<golden::Frame>& frames_;
  const std::vector<golden::Algorithm>& algorithms_;
  const config::PipelineConfig& config_;
  bool compare_stencil_;
  std::optional<std::size_t> images_at_;
  std::vector<AlgorithmVerdict> verdicts_;
  std::vector<golden::FrameResult> image_results_;
  std::size_t checked_ = 0;
  ProgressLine progress_;
};

}  // namespace hsvsim::testbench
