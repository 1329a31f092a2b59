#pragma once
// The scoreboard: per frame and algorithm, the TLM model's stencil buffer and shadow mask
// against the golden model's, pixel for pixel. A mismatch names the frame, the algorithm,
// the first differing pixel and its tile, expected and actual values, and the volumes whose
// triangles cover that pixel (the suspects).

#include <cstdint>
#include <string>
#include <vector>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"

namespace hsvsim::testbench {

struct FrameCheck {
  bool exact = true;
  std::uint64_t stencil_pixels = 0, mask_pixels = 0;  // pixels that differ
  std::string message;                                // empty when exact
};

// compare_stencil is false where the stencil buffer is legitimately not comparable (the
// 1-bit Smin / Smax encoding resolves uniform tiles to 0 / 1).
FrameCheck checkFrame(const golden::FrameContext& ctx, const golden::FrameResult& expected,
                      const golden::FrameResult& actual, bool compare_stencil);

// Ids of the volumes with a set-up triangle covering the pixel centre.
std::vector<std::uint32_t> volumesCovering(const golden::FrameContext& ctx, std::int32_t px,
                                           std::int32_t py);

}  // namespace hsvsim::testbench
