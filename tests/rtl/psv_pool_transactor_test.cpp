// The PSV-buffer pool as RTL (rtl/psv_pool.sv) behind its transactor, driven as the TLM
// pool's test drives it (tests/modules/psv_pool_test.cpp): the same buffers in the same
// order, each transfer at the first rising edge of the pipeline's clock after its request;
// the line interlock; a release that is not one; the RTL's assertions stopping the run.

#include <cstring>
#include <deque>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "Vpsv_pool.h"
#include "modules/control_port.h"
#include "modules/psv_pool.h"
#include "rtl/psv_pool_transactor.h"
#include "rtl/verilator_messages.h"
#include "stimuli/split_mix.h"
#include "support/pin_bench.h"
#include "support/pool_bench.h"
#include "support/scripted_initiator.h"
#include "support/systemc_test_main.h"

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

void locksLowestFreeBufferAndWaitsForARelease(config::TimingMode mode) {
  PsvPoolTransactor pool("pool", poolConfig(mode, 3));
  test::PoolBench bench("bench", pool, mode);
  sc_core::sc_start();
  ASSERT_TRUE(bench.done);
  EXPECT_EQ(bench.locked, (std::vector<std::uint32_t>{0, 1, 2, 1, 2}));
  // After the reset's two cycles, one lock per rising edge; a lock that waits for a
  // release is served at the release's edge (the block passes a released buffer on).
  EXPECT_EQ(bench.locked_at[0], 3 * kPeriod);
  EXPECT_EQ(bench.locked_at[2], 5 * kPeriod);
  EXPECT_EQ(bench.locked_at[3], sc_core::sc_time(1, sc_core::SC_US) + kPeriod);
  EXPECT_EQ(bench.locked_at[4], sc_core::sc_time(2, sc_core::SC_US) + kPeriod);
  EXPECT_EQ(pool.locked(), 2u);
  std::map<std::string, double> s;
  for (const mem::Statistic& e : pool.statistics()) s[e.name] = e.value;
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

// A stage's thread in the interlock: no local time to bring in, a plain wait for the event.
modules::StageWaits plainWaits() {
  return {[] {},
          [](const sc_core::sc_event& e, const std::string&, const std::function<bool()>& ready) {
            while (!ready()) sc_core::wait(e);
          }};
}

TEST(PsvPoolRtl, TheInterlockHoldsRangesUntilTheirReleaseAndStage2WinsATie) {
  PsvPoolTransactor pool("pool", poolConfig(config::TimingMode::LooselyTimed, 2));
  const sc_core::sc_time start(100, sc_core::SC_NS);
  sc_core::sc_time stage2_held, stage1_second_held;
  test::ScriptedInitiator stage1("stage1", [&](test::ScriptedInitiator&) {
    sc_core::wait(start);
    pool.holdLines(0x40, 0xc0, PsvBufferPool::kStage1, plainWaits());  // a clear block
    sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
    pool.releaseLines(0x40, 0xc0, PsvBufferPool::kStage1);
    // Both ask for 0x200 at the same time: Stage 2 has it first.
    sc_core::wait(start + sc_core::sc_time(2, sc_core::SC_US) - sc_core::sc_time_stamp());
    pool.holdLines(0x200, 0x200, PsvBufferPool::kStage1, plainWaits());
    stage1_second_held = sc_core::sc_time_stamp();
    pool.releaseLines(0x200, 0x200, PsvBufferPool::kStage1);
  });
  test::ScriptedInitiator stage2("stage2", [&](test::ScriptedInitiator&) {
    sc_core::wait(start + 10 * kPeriod);
    pool.holdLines(0x100, 0x100, PsvBufferPool::kStage2, plainWaits());  // not in the range
    EXPECT_EQ(sc_core::sc_time_stamp(), start + 11 * kPeriod);
    pool.releaseLines(0x100, 0x100, PsvBufferPool::kStage2);
    pool.holdLines(0x80, 0x80, PsvBufferPool::kStage2, plainWaits());  // in it: waits
    stage2_held = sc_core::sc_time_stamp();
    pool.releaseLines(0x80, 0x80, PsvBufferPool::kStage2);
    sc_core::wait(start + sc_core::sc_time(2, sc_core::SC_US) - sc_core::sc_time_stamp());
    pool.holdLines(0x200, 0x200, PsvBufferPool::kStage2, plainWaits());
    EXPECT_EQ(sc_core::sc_time_stamp(), start + sc_core::sc_time(2, sc_core::SC_US) + kPeriod);
    sc_core::wait(5 * kPeriod);
    pool.releaseLines(0x200, 0x200, PsvBufferPool::kStage2);
  });
  stage1.socket.bind(pool.lock.socket);
  stage2.socket.bind(pool.release.socket);
  sc_core::sc_start();
  // Stage 1 holds the block from the first edge after `start` for 1 us; its release goes
  // through at the first edge after that, Stage 2's waiting hold at the next.
  EXPECT_EQ(stage2_held, start + kPeriod + sc_core::sc_time(1, sc_core::SC_US) + 2 * kPeriod);
  // Stage 1's hold of 0x200 waits for Stage 2's release, 5 cycles after its hold.
  EXPECT_EQ(stage1_second_held, start + sc_core::sc_time(2, sc_core::SC_US) + 8 * kPeriod);
}

// One scripted stage on a pool's lock and release registers: lock or release (the oldest
// buffer it holds), one operation every 10 cycles; at most `buffers` held, so no lock waits.
class ScriptedStages : public sc_core::sc_module {
 public:
  std::vector<std::uint32_t> locked;
  std::vector<sc_core::sc_time> locked_at;

  ScriptedStages(const sc_core::sc_module_name& name, PsvBufferPool& pool,
                 const std::vector<bool>& is_lock, config::TimingMode mode)
      : sc_core::sc_module(name),
        is_lock_(is_lock),
        lock_port_("lock_port", mode),
        release_port_("release_port", mode) {
    lock_port_.socket.bind(pool.lock.socket);
    release_port_.socket.bind(pool.release.socket);
    SC_HAS_PROCESS(ScriptedStages);
    SC_THREAD(run);
  }

 private:
  void run() {
    std::deque<std::uint32_t> held;
    for (std::size_t i = 0; i < is_lock_.size(); ++i) {
      wait(10.0 * static_cast<double>(i + 1) * kPeriod - sc_core::sc_time_stamp());
      std::uint32_t b = 99;
      if (is_lock_[i]) {
        wait(lock_port_.transport({false, PsvBufferPool::kLockRegister, &b, sizeof b}));
        held.push_back(b);
        locked.push_back(b);
        locked_at.push_back(sc_core::sc_time_stamp());
      } else {
        b = held.front();
        held.pop_front();
        wait(release_port_.transport({true, PsvBufferPool::kReleaseRegister, &b, sizeof b}));
      }
    }
  }

  const std::vector<bool>& is_lock_;
  ControlPort lock_port_, release_port_;
};

// A random script of locks and releases given to both twins: the RTL locks the buffers the
// TLM pool locks, each within two cycles of the TLM pool's answer.
TEST(PsvPoolRtl, LocksTheBuffersTheTlmPoolLocks) {
  const config::PipelineConfig c = poolConfig(config::TimingMode::LooselyTimed, 4);
  std::vector<bool> is_lock;
  stimuli::SplitMix rng(7);
  for (std::uint32_t held = 0, i = 0; i < 400; ++i) {
    const bool lock = held == 0 || (held < 4 && rng.chance(0.5));
    is_lock.push_back(lock);
    held = lock ? held + 1 : held - 1;
  }
  modules::PsvPool tlm("tlm", 4, c.pipeline.timing);
  PsvPoolTransactor rtl("rtl", c);
  ScriptedStages on_tlm("on_tlm", tlm, is_lock, c.pipeline.timing);
  ScriptedStages on_rtl("on_rtl", rtl, is_lock, c.pipeline.timing);
  sc_core::sc_start();
  ASSERT_GT(on_tlm.locked.size(), 150u);
  EXPECT_EQ(on_rtl.locked, on_tlm.locked);
  ASSERT_EQ(on_rtl.locked_at.size(), on_tlm.locked_at.size());
  for (std::size_t i = 0; i < on_tlm.locked_at.size(); ++i) {
    EXPECT_LE(on_rtl.locked_at[i], on_tlm.locked_at[i] + 2 * kPeriod) << "lock " << i;
  }
}

// A release of a buffer nobody locked: the block's release_of_unlocked assertion stops the
// run with the block, the edge and the assertion's message.
TEST(PsvPoolRtl, AReleaseOfAnUnlockedBufferFailsTheBlocksAssertion) {
  PsvPoolTransactor pool("pool", poolConfig(config::TimingMode::LooselyTimed, 4));
  test::ExpectedReports expected(kRtlAssertion, sc_core::SC_ERROR);
  test::ScriptedInitiator stage2("stage2", [&](test::ScriptedInitiator& i) {
    std::vector<unsigned char> data{2, 0, 0, 0};
    i.transact(::tlm::TLM_WRITE_COMMAND, PsvBufferPool::kReleaseRegister, data);
  });
  stage2.socket.bind(pool.release.socket);
  test::ScriptedInitiator stage1("stage1", [](test::ScriptedInitiator&) {});
  stage1.socket.bind(pool.lock.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
  ASSERT_EQ(expected.count(), 1);
  EXPECT_NE(expected.lastMessage().find("pool: an RTL assertion failed at the rising edge of 6 ns"),
            std::string::npos)
      << expected.lastMessage();
  EXPECT_NE(expected.lastMessage().find("release_of_unlocked"), std::string::npos);
  EXPECT_NE(expected.lastMessage().find("release of buffer 2, which is not locked"),
            std::string::npos);
}

// Stage 1's interlock calls, run until the block stops it: the assertion named fires.
void expectInterlockAssertion(const std::function<void(PsvPoolTransactor&)>& script,
                              const std::string& assertion, const std::string& message) {
  PsvPoolTransactor pool("pool", poolConfig(config::TimingMode::LooselyTimed, 4));
  test::ExpectedReports expected(kRtlAssertion, sc_core::SC_ERROR);
  test::ScriptedInitiator stage1("stage1", [&](test::ScriptedInitiator&) {
    sc_core::wait(sc_core::sc_time(100, sc_core::SC_NS));
    script(pool);
  });
  stage1.socket.bind(pool.lock.socket);
  test::ScriptedInitiator stage2("stage2", [](test::ScriptedInitiator&) {});
  stage2.socket.bind(pool.release.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
  ASSERT_GE(expected.count(), 1);
  EXPECT_NE(expected.lastMessage().find(assertion), std::string::npos) << expected.lastMessage();
  EXPECT_NE(expected.lastMessage().find(message), std::string::npos) << expected.lastMessage();
}

// A stage letting go of lines it never held: drop_of_unheld.
TEST(PsvPoolRtl, ADropOfLinesNotHeldFailsTheBlocksAssertion) {
  expectInterlockAssertion(
      [](PsvPoolTransactor& pool) { pool.releaseLines(0x140, 0x140, PsvBufferPool::kStage1); },
      "drop_of_unheld", "stage 1 drops lines from 5");
}

TEST(PsvPoolRtl, HoldingALineTwiceFailsTheBlocksAssertion) {
  expectInterlockAssertion(
      [](PsvPoolTransactor& pool) {
        pool.holdLines(0x40, 0x80, PsvBufferPool::kStage1, plainWaits());
        pool.holdLines(0x80, 0x80, PsvBufferPool::kStage1, plainWaits());
      },
      "hold_of_held", "stage 1 holds a line of 2..2 twice");
}

TEST(PsvPoolRtl, ARangeEndingBeforeItStartsFailsTheBlocksAssertion) {
  expectInterlockAssertion(
      [](PsvPoolTransactor& pool) {
        pool.holdLines(0x80, 0x40, PsvBufferPool::kStage1, plainWaits());
      },
      "hold_backwards", "stage 1 holds lines 2..1, last before first");
}

TEST(PsvPoolRtl, MoreHeldRangesThanTheTableFailsTheBlocksAssertion) {
  expectInterlockAssertion(
      [](PsvPoolTransactor& pool) {
        for (std::uint64_t line = 1; line <= PsvPoolTransactor::kHoldEntries + 1; ++line) {
          pool.holdLines(line * 0x40, line * 0x40, PsvBufferPool::kStage1, plainWaits());
        }
      },
      "hold_into_full_table", "stage 1 holds more than 8 lines");
}

// The psv-pool-releases-early fault in the RTL: every second lock leaves its buffer free, so
// the next lock takes it again, as in the TLM pool.
TEST(PsvPoolRtl, TheReleasesEarlyFaultLeavesEverySecondLockedBufferFree) {
  const config::PipelineConfig c = poolConfig(config::TimingMode::LooselyTimed, 4);
  const std::vector<bool> is_lock{true, true, true, true, false, false};
  modules::PsvPool tlm("tlm", 4, c.pipeline.timing, &modules::kPsvPoolReleasesEarly);
  PsvPoolTransactor rtl("rtl", c, &modules::kPsvPoolReleasesEarly);
  ScriptedStages on_tlm("on_tlm", tlm, is_lock, c.pipeline.timing);
  ScriptedStages on_rtl("on_rtl", rtl, is_lock, c.pipeline.timing);
  sc_core::sc_start();
  EXPECT_EQ(on_tlm.locked, (std::vector<std::uint32_t>{0, 1, 1, 2}));
  EXPECT_EQ(on_rtl.locked, on_tlm.locked);
  EXPECT_EQ(rtl.locked(), tlm.locked());
}

// The block alone on pins a test drives (tests/support/pin_bench.h), with two buffers.
class PoolPins : public test::PinBenchClock {
 public:
  sc_core::sc_signal<std::uint32_t> cfg_buffers{"cfg_buffers"}, lock_buffer{"lock_buffer"},
      release_buffer{"release_buffer"}, locked{"locked"}, locked_count{"locked_count"};
  sc_core::sc_signal<bool> lock_valid{"lock_valid"}, lock_ready{"lock_ready"},
      lock_fault{"lock_fault"}, release_valid{"release_valid"}, release_ready{"release_ready"};
  struct Stage {
    sc_core::sc_signal<bool> hold_valid, hold_ready, drop_valid;
    sc_core::sc_signal<std::uint32_t> hold_first, hold_last, drop_first, held;
  };
  Stage s1, s2;
  Vpsv_pool block{"block"};

  explicit PoolPins(const sc_core::sc_module_name& name) : test::PinBenchClock(name) {
    block.clk_i(clk);
    block.rst_ni(rst_n);
    block.cfg_buffers_i(cfg_buffers);
    block.lock_valid_i(lock_valid);
    block.lock_ready_o(lock_ready);
    block.lock_buffer_o(lock_buffer);
    block.lock_fault_i(lock_fault);
    block.release_valid_i(release_valid);
    block.release_ready_o(release_ready);
    block.release_buffer_i(release_buffer);
    block.s1_hold_valid_i(s1.hold_valid);
    block.s1_hold_ready_o(s1.hold_ready);
    block.s1_hold_first_i(s1.hold_first);
    block.s1_hold_last_i(s1.hold_last);
    block.s1_drop_valid_i(s1.drop_valid);
    block.s1_drop_first_i(s1.drop_first);
    block.s1_held_o(s1.held);
    block.s2_hold_valid_i(s2.hold_valid);
    block.s2_hold_ready_o(s2.hold_ready);
    block.s2_hold_first_i(s2.hold_first);
    block.s2_hold_last_i(s2.hold_last);
    block.s2_drop_valid_i(s2.drop_valid);
    block.s2_drop_first_i(s2.drop_first);
    block.s2_held_o(s2.held);
    block.locked_o(locked);
    block.locked_count_o(locked_count);
    cfg_buffers.write(2);
  }
};

// Both buffers are locked at cycles 0 and 1; the third lock waits and is withdrawn.
TEST(PsvPoolRtl, ALockWithdrawnBeforeItsBufferFailsTheBlocksAssertion) {
  PoolPins pins("pins");
  test::expectAssertion<PoolPins>(
      pins, [](PoolPins& p, int cycle) { p.lock_valid.write(cycle < 3); }, "lock_valid_held",
      "lock request withdrawn before it was served");
}

// Stage 2 holds line 7; Stage 1's hold of lines 6..8 waits, and turns into one of line 9.
TEST(PsvPoolRtl, AHoldRequestChangedBeforeItsGrantFailsTheBlocksAssertion) {
  PoolPins pins("pins");
  test::expectAssertion<PoolPins>(
      pins,
      [](PoolPins& p, int cycle) {
        p.s2.hold_valid.write(cycle == 0);
        p.s2.hold_first.write(7);
        p.s2.hold_last.write(7);
        p.s1.hold_valid.write(cycle >= 2);
        p.s1.hold_first.write(cycle < 4 ? 6 : 9);
        p.s1.hold_last.write(cycle < 4 ? 8 : 9);
      },
      "hold_request_held", "stage 1's hold request changed before it was served");
}

}  // namespace
}  // namespace hsvsim::rtl
