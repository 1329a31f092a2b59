#pragma once
// The four shadow-volume algorithms the model compares (docs/golden.md).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsvsim::golden {

enum class Algorithm : std::uint8_t {
  BruteForce,          // BF: per-pixel stencil with zmin/zmax culling
  DepthBounds,         // DB: BF plus the per-volume depth-bounds test (UltraShadow)
  Hierarchical,        // H: two-stage tile classification, Smin/Smax, FS
  HierarchicalBounds,  // H+DB: depth-bounds rejection of tiles before Stage 1
};

inline constexpr std::array<Algorithm, 4> kAllAlgorithms = {
    Algorithm::BruteForce, Algorithm::DepthBounds, Algorithm::Hierarchical,
    Algorithm::HierarchicalBounds};

// Short name used on the command line and in file names: bf, db, h, hdb.
std::string_view algorithmKey(Algorithm a);
// Name as in the paper's tables: BF, DB, H, H+DB.
std::string_view algorithmLabel(Algorithm a);
std::optional<Algorithm> parseAlgorithm(std::string_view key);
// The keys of `algorithms` joined by commas ("bf,h"), as --algorithm takes them.
std::string algorithmKeyList(const std::vector<Algorithm>& algorithms);

constexpr bool usesDepthBounds(Algorithm a) {
  return a == Algorithm::DepthBounds || a == Algorithm::HierarchicalBounds;
}
constexpr bool isHierarchical(Algorithm a) {
  return a == Algorithm::Hierarchical || a == Algorithm::HierarchicalBounds;
}

}  // namespace hsvsim::golden
