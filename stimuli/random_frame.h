#pragma once
// Constrained-random frames for `hsvsim verify` (docs/verification.md): occluders and
// shadow volumes built in window space so that they hit, on purpose, the corner cases of
// the hardware. Each corner case has a weight; the seed alone fixes the frame (SplitMix,
// no std distributions).

#include <cstdint>

#include "golden/frame.h"

namespace hsvsim::stimuli {

// Chances (per frame, per volume or per vertex, each in [0, 1]) and relative weights of the
// volume shapes (each >= 0, not all 0).
struct RandomFrameWeights {
  // Per frame.
  double many_volumes = 0.15;  // 16..40 volumes instead of 1..8: more than the PSV buffers
  double background = 0.7;     // a screen-filling occluder behind the others
  // Per volume: its shape, by relative weight.
  double prism = 3.0;          // a window-space prism of moderate size
  double infinite = 2.0;       // swept to infinity: w = 0 vertices
  double near_crossing = 1.0;  // reaches in front of the near plane (clipped, Z-fail)
  double tiny = 1.0;           // within a pixel or two
  double huge = 1.0;           // larger than the screen
  double degenerate = 0.5;     // a base of zero area
  double edge_aligned = 1.0;   // base edges along pixel rows and columns, on tile corners
  double open = 0.5;           // a prism with faces missing (not watertight)
  double wrap = 0.3;           // 256..280 coincident faces: the 8-bit stencil wraps around
  // Per volume.
  double zpass = 0.4;      // Z-pass, of the volumes clear of the near plane
  double no_bounds = 0.2;  // no depth bounds (DB tests [0, 1])
  // Per vertex: on a pixel centre or a tile corner rather than anywhere.
  double aligned = 0.6;
};

struct RandomFrameOptions {
  std::uint64_t seed = 1;
  std::uint32_t width = 64, height = 64;
  std::uint32_t tile_size = 8;  // the grid of the tile corners vertices are put on
  RandomFrameWeights weights;
};

// The weights must be in range (verify/verify_weights.h checks them); throws
// std::invalid_argument when no volume shape has a weight.
golden::Frame makeRandomFrame(const RandomFrameOptions& options);

}  // namespace hsvsim::stimuli
