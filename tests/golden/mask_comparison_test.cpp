// Mask comparison names the first differing pixel, its tile, and both values.

#include <gtest/gtest.h>

#include "golden/mask_comparison.h"

namespace hsvsim::golden {
namespace {

TEST(MaskComparison, EqualMasksHaveNoDifference) {
  const std::vector<std::uint8_t> a(64 * 48, 1);
  EXPECT_FALSE(compareMasks(a, a, 64, 8).has_value());
}

TEST(MaskComparison, NamesTheFirstDifferenceInRowOrder) {
  std::vector<std::uint8_t> expected(64 * 48, 0), actual = expected;
  actual[20 * 64 + 37] = 1;  // (37, 20)
  actual[30 * 64 + 3] = 1;
  expected[10 * 64 + 50] = 1;  // (50, 10): first in row order
  const auto d = compareMasks(expected, actual, 64, 16);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->pixels, 3u);
  EXPECT_EQ(d->px, 50);
  EXPECT_EQ(d->py, 10);
  EXPECT_EQ(d->tile_x, 3);
  EXPECT_EQ(d->tile_y, 0);
  EXPECT_EQ(d->expected, 1);
  EXPECT_EQ(d->actual, 0);
  EXPECT_EQ(describe(*d),
            "pixel (50, 10) in tile (3, 0): expected shadow, got lit (3 pixels differ)");
}

TEST(MaskComparison, SizeMismatchCountsTheMissingPixels) {
  const auto d =
      compareMasks(std::vector<std::uint8_t>(10, 0), std::vector<std::uint8_t>(7, 0), 5, 4);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->pixels, 3u);
}

}  // namespace
}  // namespace hsvsim::golden
