// The PSV-buffer pool alone: the lowest free buffer is locked first, a released buffer is
// locked again, and the statistics count locks, stalls and the most locked at once.

#include <gtest/gtest.h>

#include "modules/psv_pool.h"

namespace hsvsim::hw {
namespace {

TEST(PsvPool, LocksLowestFreeBufferAndCountsStalls) {
  PsvPool pool("pool", 3);
  EXPECT_EQ(pool.lock(), 0u);
  EXPECT_EQ(pool.lock(), 1u);
  EXPECT_EQ(pool.lock(), 2u);
  EXPECT_FALSE(pool.available());
  pool.countStall();
  pool.release(1);
  EXPECT_TRUE(pool.available());
  EXPECT_EQ(pool.locked(), 2u);
  EXPECT_EQ(pool.lock(), 1u);
  pool.release(2);
  pool.release(0);
  EXPECT_EQ(pool.lock(), 0u);
  std::map<std::string, double> s;
  for (const mem::Statistic& e : pool.statistics()) s[e.name] = e.value;
  EXPECT_EQ(s["locks"], 5);
  EXPECT_EQ(s["stalls"], 1);
  EXPECT_EQ(s["max_locked"], 3);
  EXPECT_EQ(s["buffers"], 3);
}

}  // namespace
}  // namespace hsvsim::hw
