#pragma once
// The depth buffer read back from memory (tiled layout) into screen layout, without time:
// the values the per-pixel depth tests of Stage 2 and the lighting pass use. Their timed
// Z traffic is issued per tile at the compressed size (docs/hardware.md).

#include <vector>

#include "golden/depth_buffer.h"
#include "modules/frame_layout.h"
#include "modules/memory_port.h"

namespace hsvsim::modules {

// scratch holds one row of tiles between calls, so that a frame allocates nothing.
void readDepthBuffer(MemoryPort& port, const FrameLayout& layout, golden::DepthBuffer& out,
                     std::vector<float>& scratch);

}  // namespace hsvsim::modules
