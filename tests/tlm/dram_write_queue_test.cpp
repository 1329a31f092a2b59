// DramWriteQueue, the loosely-timed DRAM's fr-fcfs write queue: a write's acknowledgement,
// reads passing queued writes, the drain between the watermarks, the back-pressure of a
// full channel, row hits first within a drain, and the drain at a frame's end; cycles
// computed here from the preset's timings.

#include <gtest/gtest.h>

#include "tlm/dram_write_queue.h"

namespace hsvsim::mem {
namespace {

struct Bench {
  Bench() : config(makeConfig()), timing(config), queue(timing, config) {}
  static config::DramConfig makeConfig() {
    config::DramConfig c = *config::dramPreset("ddr-2004");
    c.channel_interleave_bytes = 0;  // one row of a bank in each channel's chunk
    return c;
  }
  // The address of (row, bank) in channel 0, burst `column`.
  std::uint64_t address(std::uint64_t row, std::uint32_t bank, std::uint32_t column = 0) const {
    return ((row * config.banks + bank) * config.channels) * config.row_bytes +
           std::uint64_t{column} * config.burstBytes();
  }
  config::DramConfig config;
  DramTimingModel timing;
  DramWriteQueue queue;
};

TEST(DramWriteQueue, AWriteIsAcknowledgedWhenItsDataWouldMoveAndLeftQueued) {
  Bench b;
  const config::DramTimings& t = b.config.t;
  EXPECT_EQ(b.queue.post(100, b.address(0, 0), b.config.burstBytes()),
            100 + t.tCWL + b.config.burstCycles());
  EXPECT_EQ(b.queue.post(100, b.address(0, 0, 1), 2 * b.config.burstBytes()),
            100 + t.tCWL + 2 * b.config.burstCycles());
  EXPECT_EQ(b.timing.totals().bursts_written, 0u) << "posted, not yet served";
  EXPECT_EQ(b.queue.drains(), 0u);
}

TEST(DramWriteQueue, AReadPassesTheQueuedWrites) {
  Bench b;
  const config::DramTimings& t = b.config.t;
  for (std::uint32_t i = 0; i < 3; ++i) b.queue.post(0, b.address(1, 0, i), b.config.burstBytes());
  // The read finds the bank idle: a row miss, as if no write had come.
  EXPECT_EQ(b.timing.access(0, b.address(0, 0), b.config.burstBytes(), false),
            t.tRCD + t.tCL + b.config.burstCycles());
}

TEST(DramWriteQueue, AChannelAtItsHighWatermarkDrainsToItsLowOne) {
  Bench b;
  const std::uint32_t high = b.config.write_drain_high, low = b.config.write_drain_low;
  for (std::uint32_t i = 0; i + 1 < high; ++i) {
    b.queue.post(i, b.address(0, 0, i), b.config.burstBytes());
  }
  EXPECT_EQ(b.timing.totals().bursts_written, 0u);
  b.queue.post(high, b.address(0, 0, high), b.config.burstBytes());
  EXPECT_EQ(b.queue.drains(), 1u);
  EXPECT_EQ(b.timing.totals().bursts_written, high - low);
  // Another channel's writes are its own queue's.
  b.queue.post(high, b.address(0, 0) + b.config.row_bytes, b.config.burstBytes());
  EXPECT_EQ(b.timing.totals().bursts_written, high - low);
  b.queue.closeFrame();
  EXPECT_EQ(b.queue.drains(), 0u);
}

TEST(DramWriteQueue, AChannelFullOfWritesBeingServedHoldsTheNextOneBack) {
  Bench b;
  const config::DramTimings& t = b.config.t;
  ASSERT_EQ(b.config.queue_depth, 16u);
  // 12 writes drain 8 (high 12 to low 4); 4 more fill the channel: 8 queued, 8 served.
  for (std::uint32_t i = 0; i < 16; ++i) {
    EXPECT_EQ(b.queue.post(0, b.address(0, 0, i), b.config.burstBytes()),
              t.tCWL + b.config.burstCycles())
        << i;
  }
  // The 17th waits for the first drained write, a row miss from cycle 0, to end.
  const std::uint64_t first_end = t.tRCD + t.tCWL + b.config.burstCycles();
  EXPECT_EQ(b.queue.post(0, b.address(0, 0, 16), b.config.burstBytes()),
            first_end + t.tCWL + b.config.burstCycles());
}

TEST(DramWriteQueue, ADrainServesRowHitsFirstThenTheOldest) {
  Bench b;
  // Row 0 of bank 0 open.
  b.timing.access(0, b.address(0, 0), b.config.burstBytes(), false);
  b.queue.post(1000, b.address(1, 0), b.config.burstBytes());     // older, a conflict
  b.queue.post(1000, b.address(0, 0, 1), b.config.burstBytes());  // newer, a hit
  b.queue.drainAll(1000);
  // Oldest first would have been two conflicts; the hit went first, then the conflict.
  EXPECT_EQ(b.timing.totals().row_hits, 1u);
  EXPECT_EQ(b.timing.totals().row_conflicts, 1u);
}

TEST(DramWriteQueue, DrainAllServesEveryWriteAndReturnsTheLastDataEnd) {
  Bench b;
  const config::DramTimings& t = b.config.t;
  EXPECT_EQ(b.queue.drainAll(50), 50u) << "nothing queued";
  b.queue.post(10, b.address(0, 0), b.config.burstBytes());
  // Served at the drain's cycle, not before: ACT at 50, WR tRCD later, data tCWL after.
  EXPECT_EQ(b.queue.drainAll(50), 50 + t.tRCD + t.tCWL + b.config.burstCycles());
  EXPECT_EQ(b.timing.totals().bursts_written, 1u);
  // Its 40 cycles in the queue are not the DRAM's contention: the writer was answered.
  EXPECT_EQ(b.timing.occupancy().contention_cycles, 0u);
  EXPECT_EQ(b.timing.occupancy().residence_cycles, t.tRCD + t.tCWL + b.config.burstCycles());
  EXPECT_EQ(b.queue.drainAll(500), 500u) << "the queue is empty again";
}

}  // namespace
}  // namespace hsvsim::mem
