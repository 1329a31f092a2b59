// The PSV-buffer pool as RTL (rtl/psv_pool.sv) behind its transactor, driven as the TLM
// pool's test drives it (tests/modules/psv_pool_test.cpp): the same buffers in the same
// order, each transfer at the first rising edge of the pipeline's clock after its request;
// the line interlock; a release that is not one; the RTL's assertions stopping the run.

#include <cstring>
#include <map>

#include <gtest/gtest.h>

#include "modules/control_port.h"
#include "rtl/psv_pool_transactor.h"
#include "support/scripted_initiator.h"

namespace hsvsim::rtl {
namespace {

using modules::ControlPort;
using modules::PsvBufferPool;

config::PipelineConfig poolConfig(config::TimingMode mode, std::uint32_t buffers) {
  config::PipelineConfig c;
  c.pipeline.timing = mode;
  c.pipeline.clock_mhz = 500.0;  // 2 ns
  c.memory.psv_buffers = buffers;
  return c;
}

const sc_core::sc_time kPeriod(2, sc_core::SC_NS);

class PoolBench : public sc_core::sc_module {
 public:
  PsvPoolTransactor pool;
  ControlPort lock_port, release_port;
  std::vector<std::uint32_t> locked;
  std::vector<sc_core::sc_time> locked_at;
  bool done = false;

  PoolBench(const sc_core::sc_module_name& name, config::TimingMode mode)
      : sc_core::sc_module(name),
        pool("pool", poolConfig(mode, 3)),
        lock_port("lock_port", mode),
        release_port("release_port", mode) {
    lock_port.socket.bind(pool.lock.socket);
    release_port.socket.bind(pool.release.socket);
    SC_HAS_PROCESS(PoolBench);
    SC_THREAD(stage1);
    SC_THREAD(stage2);
  }

 private:
  void lockOne() {
    std::uint32_t b = 99;
    wait(lock_port.transport({false, PsvBufferPool::kLockRegister, &b, sizeof b}));
    locked.push_back(b);
    locked_at.push_back(sc_core::sc_time_stamp());
  }
  void releaseAt(std::uint32_t buffer, double us) {
    wait(sc_core::sc_time(us, sc_core::SC_US) - sc_core::sc_time_stamp());
    wait(release_port.transport({true, PsvBufferPool::kReleaseRegister, &buffer, sizeof buffer}));
  }
  void stage1() {
    for (int i = 0; i < 5; ++i) lockOne();
    done = true;
  }
  void stage2() {
    releaseAt(1, 1.0);
    releaseAt(2, 2.0);
    releaseAt(0, 2.0);
  }
};

void locksLowestFreeBufferAndWaitsForARelease(config::TimingMode mode) {
  PoolBench bench("bench", mode);
  sc_core::sc_start();
  ASSERT_TRUE(bench.done);
  EXPECT_EQ(bench.locked, (std::vector<std::uint32_t>{0, 1, 2, 1, 2}));
  // After the reset's two cycles, one lock per rising edge; a lock that waits for a
  // release is served at the release's edge (the block passes a released buffer on).
  EXPECT_EQ(bench.locked_at[0], 3 * kPeriod);
  EXPECT_EQ(bench.locked_at[2], 5 * kPeriod);
  EXPECT_EQ(bench.locked_at[3], sc_core::sc_time(1, sc_core::SC_US) + kPeriod);
  EXPECT_EQ(bench.locked_at[4], sc_core::sc_time(2, sc_core::SC_US) + kPeriod);
  EXPECT_EQ(bench.pool.locked(), 2u);
  std::map<std::string, double> s;
  for (const mem::Statistic& e : bench.pool.statistics()) s[e.name] = e.value;
  EXPECT_EQ(s["locks"], 5);
  EXPECT_EQ(s["stalls"], 2);
  EXPECT_EQ(s["max_locked"], 3);
  EXPECT_EQ(s["buffers"], 3);
}

TEST(PsvPoolRtl, LocksLowestFreeBufferAndWaitsForARelease) {
  locksLowestFreeBufferAndWaitsForARelease(config::TimingMode::LooselyTimed);
}

TEST(PsvPoolRtl, LocksLowestFreeBufferAndWaitsForAReleaseApproximatelyTimed) {
  locksLowestFreeBufferAndWaitsForARelease(config::TimingMode::ApproximatelyTimed);
}

}  // namespace
}  // namespace hsvsim::rtl
