#pragma once
// What Stage 1 found each tile to be, per volume and over a frame: the classes of the
// paper's Figure 1 and the tile counters of Table 1.

#include <cstdint>
#include <vector>

#include "golden/counters.h"
#include "golden/stencil_op.h"

namespace hsvsim::golden {

// Per-tile record of the hierarchical algorithm over a frame, for Figure 1.
struct TileClassification {
  std::vector<std::uint8_t> boundary;       // boundary for at least one volume
  std::vector<std::uint8_t> per_pixel;      // rasterized per pixel in Stage 2 at least once
  std::vector<std::uint8_t> lowres_shadow;  // a volume's sample point ended in shadow
};

// A tile Stage 1 classified for one volume, by its PSV entry at ESV.
enum class VolumeTileClass : std::uint8_t { Boundary, Shadow, Lit };

// Counts the tile's class for one volume and records it in the frame's classification.
inline VolumeTileClass recordVolumeTileClass(std::int32_t tile, bool boundary, std::uint8_t stencil,
                                             Counters& c, TileClassification& frame_tiles) {
  const bool shadow = stencil != kStencilClear;
  if (shadow) frame_tiles.lowres_shadow[tile] = 1;
  if (boundary) {
    ++c.tiles_boundary;
    frame_tiles.boundary[tile] = 1;
    return VolumeTileClass::Boundary;
  }
  if (shadow) {
    ++c.tiles_shadow;
    return VolumeTileClass::Shadow;
  }
  ++c.tiles_lit;
  return VolumeTileClass::Lit;
}

}  // namespace hsvsim::golden
