#include "modules/tile_decision.h"

#include "golden/stencil_op.h"
#include "golden/tile_classifier.h"

namespace hsvsim::modules {
namespace {

std::uint8_t encode(std::uint8_t stencil, std::uint32_t smin_smax_bits) {
  return smin_smax_bits == 1 ? static_cast<std::uint8_t>(stencil != 0) : stencil;
}

}  // namespace

TileDecision decideTile(const TileDecisionInputs& in, std::uint32_t smin_smax_bits) {
  TileDecision d;
  d.counted = in.relation == golden::countedRelation(in.method);
  d.full_shadow = in.full_shadow;
  if (in.first) {
    d.clear_first = true;
    d.full_shadow = in.smin > golden::kStencilClear || in.fault_full_shadow;
    d.fs_set_at_first = d.full_shadow;
  }
  if (d.full_shadow) {
    d.path = kStage2FsSkip;
    return d;
  }
  if (!in.classified) {
    // Every tile is a boundary tile until the classification is complete.
    d.force = true;
  } else if (!in.boundary && in.psv_stencil != golden::kStencilClear) {
    // Fully in shadow: Smin / Smax from the PSV stencil, no per-pixel work.
    d.path = kStage2FromPsvStencil;
    d.uniform = true;
    d.uniform_value = encode(in.psv_stencil, smin_smax_bits);
    d.full_shadow = true;
    return d;
  } else if (!in.boundary && !in.forced) {
    d.path = kStage2Lit;
    return d;
  }
  if (golden::zCulled(in.method, in.relation)) {
    d.path = kStage2ZCulled;
    return d;
  }
  d.path = in.boundary ? kStage2PerPixelBoundary : kStage2PerPixelUnclassified;
  d.per_pixel = !in.fault_skip;
  return d;
}

MinMax encodeMinMax(std::uint8_t lo, std::uint8_t hi, std::uint32_t smin_smax_bits) {
  return {encode(lo, smin_smax_bits), encode(hi, smin_smax_bits)};
}

bool operator==(const TileDecision& a, const TileDecision& b) {
  return a.clear_first == b.clear_first && a.full_shadow == b.full_shadow &&
         a.fs_set_at_first == b.fs_set_at_first && a.path == b.path && a.uniform == b.uniform &&
         a.uniform_value == b.uniform_value && a.force == b.force && a.per_pixel == b.per_pixel &&
         a.counted == b.counted;
}

bool operator==(const MinMax& a, const MinMax& b) {
  return a.smin == b.smin && a.smax == b.smax;
}

std::string describe(const TileDecision& d) {
  auto flag = [](bool b) { return b ? "1" : "0"; };
  return std::string("path ") + stage2PathName(d.path) + ", clear_first " + flag(d.clear_first) +
         ", full_shadow " + flag(d.full_shadow) + ", fs_set_at_first " + flag(d.fs_set_at_first) +
         ", uniform " + flag(d.uniform) + " (" + std::to_string(d.uniform_value) + "), force " +
         flag(d.force) + ", per_pixel " + flag(d.per_pixel) + ", counted " + flag(d.counted);
}

std::string describe(const MinMax& m) {
  return "Smin " + std::to_string(m.smin) + ", Smax " + std::to_string(m.smax);
}

}  // namespace hsvsim::modules
