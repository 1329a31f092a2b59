#include "testbench/golden_run.h"

#include <stdexcept>

#include "golden/depth_bounds_precondition.h"
#include "golden/mask_comparison.h"

namespace hsvsim::testbench {

std::uint64_t AlgorithmRun::totalMismatches() const {
  std::uint64_t n = 0;
  for (std::uint64_t m : mask_mismatches) n += m;
  return n;
}

bool GoldenRun::allMatch() const {
  for (const auto& a : algorithms) {
    if (a.totalMismatches() != 0) return false;
  }
  return true;
}

GoldenRunner::GoldenRunner(const std::vector<golden::Algorithm>& algorithms,
                           std::uint32_t tile_size, double z_compression,
                           golden::DepthBoundsTest depth_bounds_test, std::string source) {
  run_.source = std::move(source);
  run_.tile_size = tile_size;
  run_.z_compression = z_compression;
  run_.depth_bounds_test = depth_bounds_test;
  for (golden::Algorithm a : algorithms) run_.algorithms.push_back({a, {}, {}, {}, {}});
}

void GoldenRunner::addFrame(const golden::Frame& frame, const FrameSink& sink) {
  if (run_.frame_indices.empty()) {
    run_.width = frame.width;
    run_.height = frame.height;
  }
  run_.frame_indices.push_back(frame.index);
  const golden::FrameContext ctx(frame);
  std::vector<golden::FrameResult> results;
  for (const AlgorithmRun& a : run_.algorithms) {
    results.push_back(golden::renderShadows(
        ctx,
        {a.algorithm, run_.tile_size, golden::kDefaultClearBlockPixels, run_.depth_bounds_test}));
  }
  // BF is the reference; render it for the comparison when it was not asked for.
  const golden::FrameResult* reference = nullptr;
  golden::FrameResult bf;
  for (const auto& r : results) {
    if (r.options.algorithm == golden::Algorithm::BruteForce) reference = &r;
  }
  if (!reference) {
    bf = golden::renderShadows(ctx, {golden::Algorithm::BruteForce, run_.tile_size});
    reference = &bf;
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    AlgorithmRun& a = run_.algorithms[i];
    const auto difference = golden::compareMasks(reference->shadow_mask, results[i].shadow_mask,
                                                 frame.width, run_.tile_size);
    const std::uint64_t differing = difference ? difference->pixels : 0;
    if (difference && a.first_mismatch.empty()) {
      a.first_mismatch =
          "frame " + std::to_string(frame.index) + ": " + golden::describe(*difference);
      if (golden::usesDepthBounds(a.algorithm)) {
        if (const auto why = golden::firstDepthBoundsViolation(frame)) {
          a.first_mismatch += "; the stream breaks DB's precondition (docs/golden.md): " + *why;
        }
      }
    }
    a.per_frame.push_back(results[i].counters);
    a.mask_mismatches.push_back(differing);
    a.total += results[i].counters;
  }
  if (sink) sink(frame, ctx, results);
}

}  // namespace hsvsim::testbench
