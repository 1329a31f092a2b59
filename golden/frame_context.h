#pragma once
// What every algorithm shares for one frame: the depth pre-pass and the shadow volumes
// clipped and set up. Built once, then rendered with each algorithm and tile size.

#include <vector>

#include "golden/depth_buffer.h"
#include "golden/frame.h"
#include "golden/prepared_volume.h"

namespace hsvsim::golden {

struct FrameContext {
  explicit FrameContext(const Frame& frame);

  const Frame& frame;
  DepthPrepassCounters prepass;
  DepthBuffer depth;
  std::vector<PreparedVolume> volumes;
};

}  // namespace hsvsim::golden
