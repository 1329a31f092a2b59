#pragma once
// Stage 2's decision for one (triangle, tile) pair of H and H+DB (paper Appendix A), as a
// function of what the stage reads for it, and the Smin / Smax of a tile after per-pixel
// work: the arithmetic both twins share, the TLM unit's (decideTile below) and the RTL's
// (rtl/stage2_decide.sv). The stage applies a decision: the PSV entry, the tile's
// hierarchical stencil, the per-pixel selection, its counters and coverage.

#include <cstdint>
#include <string>

#include "golden/frame.h"
#include "golden/tile_tests.h"
#include "modules/unit_coverage.h"

namespace hsvsim::modules {

struct TileDecisionInputs {
  bool first = false;            // the PSV entry's `first` bit for the tile
  bool boundary = false;         // its boundary bit
  std::uint8_t psv_stencil = 0;  // its stencil
  bool full_shadow = false;      // the tile's FS bit
  std::uint8_t smin = 0;         // the tile's Smin
  bool classified = false;       // the volume's classification is complete
  bool forced = false;           // rasterized per pixel before the classification ended
  golden::StencilMethod method = golden::StencilMethod::ZFail;
  golden::DepthRelation relation = golden::DepthRelation::Straddles;
  // Armed faults at this pair (tlm/fault.h): fs-too-often sets FS at a first visit with
  // Smin 0; stage2-skips-tile drops a pair's per-pixel work.
  bool fault_full_shadow = false;
  bool fault_skip = false;
};

struct TileDecision {
  bool clear_first = false;      // clear the entry's `first` bit
  bool full_shadow = false;      // the tile's FS bit from now on
  bool fs_set_at_first = false;  // this visit was the first and set FS: the tile is skipped
  Stage2Path path = kStage2FsSkip;
  bool uniform = false;  // Smin = Smax = uniform_value (from the PSV stencil)
  std::uint8_t uniform_value = 0;
  bool force = false;      // the tile joins those rasterized before classification
  bool per_pixel = false;  // the pair's triangle is rasterized in the tile
  bool counted = false;    // on the tile's counted side (the pixel selection's flag)
};

// Smin / Smax in stage2.smin_smax_bits (8, or 1: whether nonzero).
struct MinMax {
  std::uint8_t smin = 0, smax = 0;
};

bool operator==(const TileDecision& a, const TileDecision& b);
bool operator==(const MinMax& a, const MinMax& b);
// For a report: every field, by name.
std::string describe(const TileDecision& d);
std::string describe(const MinMax& m);

TileDecision decideTile(const TileDecisionInputs& in, std::uint32_t smin_smax_bits);
MinMax encodeMinMax(std::uint8_t lo, std::uint8_t hi, std::uint32_t smin_smax_bits);

}  // namespace hsvsim::modules
