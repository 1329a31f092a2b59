// The lighting pass's per-span shadow term and the Smin / Smax range against their
// per-pixel definitions, at every span start and length the SIMD loop can meet.

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "golden/hierarchical_stencil.h"
#include "golden/shade_span.h"

namespace hsvsim::golden {
namespace {

constexpr std::int32_t kRow = 48;
constexpr std::uint8_t kUntouched = 7;

struct Row {
  std::vector<float> depth = std::vector<float>(kRow);
  std::vector<std::uint8_t> stencil = std::vector<std::uint8_t>(kRow);
};

Row randomRow(std::mt19937& rng) {
  Row r;
  for (std::int32_t i = 0; i < kRow; ++i) {
    // Cleared depth (1.0), geometry just below it, and geometry elsewhere in [0, 1).
    const auto kind = static_cast<std::uint32_t>(rng() % 3);
    r.depth[i] =
        kind == 0 ? 1.0f : (kind == 1 ? 0.99999994f : static_cast<float>(rng() % 1000) / 1000.0f);
    r.stencil[i] = rng() % 2 == 0 ? 0 : static_cast<std::uint8_t>(rng());
  }
  return r;
}

// What shadeSpan must produce: the mask over [x0, x1), bytes outside left alone.
std::uint64_t expectedShade(const Row& r, const std::uint8_t* stencil, std::int32_t x0,
                            std::int32_t x1, std::vector<std::uint8_t>& mask,
                            std::uint64_t& shadowed) {
  std::uint64_t covered = 0;
  for (std::int32_t px = x0; px < x1; ++px) {
    const bool geometry = r.depth[px] < 1.0f;
    const bool shadow = geometry && stencil[px] != kStencilClear;
    mask[px] = shadow ? 1 : 0;
    covered += geometry;
    shadowed += shadow;
  }
  return covered;
}

TEST(ShadeSpan, MatchesPerPixelDefinitionAtEveryStartAndLength) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Row r = randomRow(rng);
    for (std::int32_t x0 = 0; x0 < 9; ++x0) {
      for (std::int32_t x1 = x0; x1 <= x0 + 30; ++x1) {
        std::vector<std::uint8_t> mask(kRow, kUntouched), want(kRow, kUntouched);
        std::uint64_t shadowed = 5, want_shadowed = 5;
        const std::uint64_t covered =
            shadeSpan(r.depth.data(), r.stencil.data(), mask.data(), x0, x1, shadowed);
        const std::uint64_t want_covered =
            expectedShade(r, r.stencil.data(), x0, x1, want, want_shadowed);
        ASSERT_EQ(covered, want_covered) << "span " << x0 << ".." << x1;
        ASSERT_EQ(shadowed, want_shadowed) << "span " << x0 << ".." << x1;
        ASSERT_EQ(mask, want) << "span " << x0 << ".." << x1;
      }
    }
  }
}

TEST(ShadeSpan, UniformSpanEqualsShadeSpanOverThatValue) {
  std::mt19937 rng(12);
  for (const std::uint8_t value :
       {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{128}, std::uint8_t{255}}) {
    const Row r = randomRow(rng);
    const std::vector<std::uint8_t> filled(kRow, value);
    for (std::int32_t x0 = 0; x0 < 9; ++x0) {
      for (std::int32_t x1 = x0; x1 <= x0 + 30; ++x1) {
        std::vector<std::uint8_t> mask(kRow, kUntouched), want(kRow, kUntouched);
        std::uint64_t shadowed = 0, want_shadowed = 0;
        const std::uint64_t covered =
            shadeUniformSpan(r.depth.data(), value, mask.data(), x0, x1, shadowed);
        ASSERT_EQ(covered, expectedShade(r, filled.data(), x0, x1, want, want_shadowed));
        ASSERT_EQ(shadowed, want_shadowed) << "value " << int{value};
        ASSERT_EQ(mask, want) << "value " << int{value} << " span " << x0 << ".." << x1;
      }
    }
  }
}

TEST(StencilRange, IsTheMinAndMaxOfEveryValueAddedWhateverTheRowLengths) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    StencilRange range;
    std::uint8_t lo = 255, hi = 0;
    const int rows = 1 + static_cast<int>(rng() % 8);
    for (int row = 0; row < rows; ++row) {
      // Lengths that take the 16-, the 8-value and the scalar paths, alone and together.
      std::vector<std::uint8_t> values(rng() % 40);
      for (std::uint8_t& v : values) {
        v = static_cast<std::uint8_t>(trial % 2 == 0 ? rng() : 100 + rng() % 20);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      range.add(values.data(), static_cast<std::int32_t>(values.size()));
    }
    ASSERT_EQ(range.lo(), lo) << "trial " << trial;
    ASSERT_EQ(range.hi(), hi) << "trial " << trial;
  }
}

TEST(StencilRange, OfNothingIsTheEmptyRange) {
  const StencilRange range;
  EXPECT_EQ(range.lo(), 255);
  EXPECT_EQ(range.hi(), 0);
}

TEST(StencilRange, ExtremesInEveryLaneAreFound) {
  for (std::int32_t at = 0; at < 24; ++at) {
    std::vector<std::uint8_t> values(24, 50);
    values[at] = 0;
    values[(at + 5) % 24] = 255;
    StencilRange range;
    range.add(values.data(), 24);
    EXPECT_EQ(range.lo(), 0) << "at " << at;
    EXPECT_EQ(range.hi(), 255) << "at " << at;
  }
}

}  // namespace
}  // namespace hsvsim::golden
