#pragma once
// Runs a stream through the golden model with a set of algorithms, checks every
// algorithm's shadow mask against BF's, and keeps the counters per frame.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "golden/algorithm.h"
#include "golden/counters.h"
#include "golden/frame.h"
#include "golden/shadow_renderer.h"

namespace hsvsim::testbench {

struct AlgorithmRun {
  golden::Algorithm algorithm;
  std::vector<golden::Counters> per_frame;
  std::vector<std::uint64_t> mask_mismatches;  // pixels differing from BF, per frame
  std::string first_mismatch;                  // "frame f: pixel ..." of the first, if any
  golden::Counters total;
  std::uint64_t totalMismatches() const;
};

struct GoldenRun {
  std::string source;
  std::uint32_t tile_size = 8;
  double z_compression = 0.5;
  golden::DepthBoundsTest depth_bounds_test = golden::DepthBoundsTest::Tile;
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> frame_indices;
  std::vector<AlgorithmRun> algorithms;
  bool allMatch() const;
};

// Called with each frame's results, e.g. to write its images.
using FrameSink = std::function<void(const golden::Frame&, const golden::FrameContext&,
                                     const std::vector<golden::FrameResult>&)>;

class GoldenRunner {
 public:
  GoldenRunner(const std::vector<golden::Algorithm>& algorithms, std::uint32_t tile_size,
               double z_compression, golden::DepthBoundsTest depth_bounds_test, std::string source);

  void addFrame(const golden::Frame& frame, const FrameSink& sink = {});
  const GoldenRun& run() const { return run_; }

 private:
  GoldenRun run_;
};

}  // namespace hsvsim::testbench
