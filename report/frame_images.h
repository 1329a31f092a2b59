#pragma once
// Per-frame images of docs/cli.md under <out>/frame_NNNN/: depth.pfm, and per algorithm
// <key>/stencil.pgm and <key>/shadow.pgm; figure1.png from the first hierarchical result.

#include <string>
#include <vector>

#include "golden/depth_buffer.h"
#include "golden/frame.h"
#include "golden/shadow_renderer.h"

namespace hsvsim::report {

void writeFrameImages(const std::string& out, const golden::Frame& frame,
                      const golden::DepthBuffer& depth,
                      const std::vector<golden::FrameResult>& results);

}  // namespace hsvsim::report
