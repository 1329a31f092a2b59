#pragma once
// The four panels of the paper's Figure 1, left to right: correct shadows over the shaded
// scene, low-resolution shadows (one sample per tile), boundary tiles highlighted, and the
// tiles processed per pixel (dark grey) against those copied from the low-resolution
// shadows (light grey). The image is 4 * width by height pixels.

#include <cstdint>
#include <vector>

#include "golden/depth_buffer.h"
#include "golden/shadow_renderer.h"

namespace hsvsim::report {

struct Figure1Colors {
  static constexpr std::uint8_t kBoundary[3] = {40, 200, 60};
  static constexpr std::uint8_t kPerPixel[3] = {80, 80, 80};
  static constexpr std::uint8_t kCopied[3] = {175, 175, 175};
  static constexpr std::uint8_t kUntouched[3] = {240, 240, 240};
};

// RGB, row 0 at the bottom. `hierarchical` must come from H or H+DB.
std::vector<std::uint8_t> composeFigure1(const golden::DepthBuffer& depth,
                                         const golden::FrameResult& hierarchical);

}  // namespace hsvsim::report
