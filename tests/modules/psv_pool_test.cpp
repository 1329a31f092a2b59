// The PSV-buffer pool alone, driven through its lock and release registers by scripted
// Stage 1 and Stage 2 threads, in both timing modes: the lowest free buffer is locked
// first; a lock with none free is answered when a buffer is released, with that buffer;
// the statistics count locks, stalls and the most locked at once. A release that is not one
// is an error response.

#include <algorithm>
#include <cstring>
#include <map>

#include <gtest/gtest.h>

#include "modules/psv_pool.h"
#include "support/pool_bench.h"
#include "support/scripted_initiator.h"

namespace hsvsim::modules {
namespace {

void locksLowestFreeBufferAndWaitsForARelease(config::TimingMode mode) {
  PsvPool pool("pool", 3, mode);
  test::PoolBench bench("bench", pool, mode);
  sc_core::sc_start();
  ASSERT_TRUE(bench.done);
  // 0, 1, 2 at once; the fourth waits for buffer 1's release at 1 us; the fifth for the
  // release of 2 at 2 us (0 is released after it, at the same time).
  EXPECT_EQ(bench.locked, (std::vector<std::uint32_t>{0, 1, 2, 1, 2}));
  EXPECT_EQ(bench.locked_at[2], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(bench.locked_at[3], sc_core::sc_time(1, sc_core::SC_US));
  EXPECT_EQ(bench.locked_at[4], sc_core::sc_time(2, sc_core::SC_US));
  EXPECT_EQ(pool.locked(), 2u);
  std::map<std::string, double> s;
  for (const mem::Statistic& e : pool.statistics()) s[e.name] = e.value;
  EXPECT_EQ(s["locks"], 5);
  EXPECT_EQ(s["stalls"], 2);
  EXPECT_EQ(s["max_locked"], 3);
  EXPECT_EQ(s["buffers"], 3);
}

TEST(PsvPool, LocksLowestFreeBufferAndWaitsForARelease) {
  locksLowestFreeBufferAndWaitsForARelease(config::TimingMode::LooselyTimed);
}

TEST(PsvPool, LocksLowestFreeBufferAndWaitsForAReleaseApproximatelyTimed) {
  locksLowestFreeBufferAndWaitsForARelease(config::TimingMode::ApproximatelyTimed);
}

TEST(PsvPool, ABadReleaseIsAnErrorResponse) {
  PsvPool pool("pool", 2, config::TimingMode::LooselyTimed);
  std::vector<::tlm::tlm_response_status> statuses;
  test::ScriptedInitiator stage2("stage2", [&](test::ScriptedInitiator& i) {
    const auto release = [&](std::uint32_t buffer, std::size_t length) {
      std::vector<unsigned char> data(length, 0);
      std::memcpy(data.data(), &buffer, std::min(length, sizeof buffer));
      statuses.push_back(
          i.transact(::tlm::TLM_WRITE_COMMAND, PsvPool::kReleaseRegister, data).status);
    };
    release(7, 4);  // no such buffer
    release(0, 4);  // not locked
    release(0, 2);  // not the register's width
    std::vector<unsigned char> data(4, 0);
    statuses.push_back(i.transact(::tlm::TLM_READ_COMMAND, PsvPool::kReleaseRegister, data).status);
  });
  stage2.socket.bind(pool.release.socket);
  test::ScriptedInitiator stage1("stage1", [](test::ScriptedInitiator&) {});
  stage1.socket.bind(pool.lock.socket);
  sc_core::sc_start();
  EXPECT_EQ(statuses, (std::vector<::tlm::tlm_response_status>{
                          ::tlm::TLM_GENERIC_ERROR_RESPONSE, ::tlm::TLM_GENERIC_ERROR_RESPONSE,
                          ::tlm::TLM_BURST_ERROR_RESPONSE, ::tlm::TLM_COMMAND_ERROR_RESPONSE}));
  EXPECT_EQ(pool.locked(), 0u);
}

TEST(PsvPool, TheLineInterlockHoldsEachLineAStageHoldsUntilItsRelease) {
  // Stage 1 holds two lines (one in use, one read ahead); Stage 2 waits for the second.
  PsvPool pool("pool", 2, config::TimingMode::ApproximatelyTimed);
  sc_core::sc_time stage2_held;
  test::ScriptedInitiator stage1("stage1", [&](test::ScriptedInitiator&) {
    pool.holdLines(0x40, 0x40, PsvPool::kStage1);
    pool.holdLines(0x80, 0x80, PsvPool::kStage1);
    sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
    pool.releaseLines(0x40, 0x40, PsvPool::kStage1);
    sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
    pool.releaseLines(0x80, 0x80, PsvPool::kStage1);
  });
  test::ScriptedInitiator stage2("stage2", [&](test::ScriptedInitiator&) {
    sc_core::wait(sc_core::SC_ZERO_TIME);
    EXPECT_FALSE(pool.linesFree(0x40, 0x40, PsvPool::kStage2));
    EXPECT_FALSE(pool.linesFree(0x80, 0x80, PsvPool::kStage2));
    EXPECT_TRUE(pool.linesFree(0xc0, 0xc0, PsvPool::kStage2));
    EXPECT_TRUE(pool.linesFree(0x40, 0x40, PsvPool::kStage1)) << "a stage does not wait for itself";
    while (!pool.linesFree(0x80, 0x80, PsvPool::kStage2)) sc_core::wait(pool.lineReleased());
    pool.holdLines(0x80, 0x80, PsvPool::kStage2);
    stage2_held = sc_core::sc_time_stamp();
    EXPECT_FALSE(pool.linesFree(0x80, 0x80, PsvPool::kStage1));
    pool.releaseLines(0x80, 0x80, PsvPool::kStage2);
  });
  stage1.socket.bind(pool.lock.socket);
  stage2.socket.bind(pool.release.socket);
  sc_core::sc_start();
  EXPECT_EQ(stage2_held, sc_core::sc_time(2, sc_core::SC_US));
}

}  // namespace
}  // namespace hsvsim::modules
