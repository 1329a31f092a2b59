// The DRAM target approximately timed, with scripted initiators: the phases and times of
// single accesses on each preset, back-pressure from a full channel queue, the order and
// times FR-FCFS and FCFS serve a row-conflict pattern in, computed by hand from the
// preset's timings, and FR-FCFS's reads before writes and its write drain.

#include <gtest/gtest.h>

#include "support/phase_recorder.h"
#include "support/systemc_test_main.h"
#include "tlm/dram.h"

namespace hsvsim::mem {
namespace {

using test::PhaseRecorder;

struct Bench {
  Bench(const config::DramConfig& config, PhaseRecorder::Script script)
      : dram("dram", config, config::TimingMode::ApproximatelyTimed),
        cpu("cpu", std::move(script)) {
    cpu.socket.bind(dram.target_socket);
  }
  Dram dram;
  PhaseRecorder cpu;
};

// The address of (bank, row) in channel 0, column 0: channels interleave by row_bytes,
// banks above them, rows above banks (DramTimingModel::decode).
std::uint64_t at(const config::DramConfig& c, std::uint32_t bank, std::uint64_t row) {
  return (row * c.banks + bank) * c.channels * std::uint64_t{c.row_bytes};
}

class DramAtPreset : public testing::TestWithParam<std::string> {};

// One test per process: each preset's elaboration is its own test (SystemC elaborates once).
TEST_P(DramAtPreset, ASingleReadAndWriteHaveTheFourPhasesAtTheRowMissTimes) {
  const config::DramConfig c = *config::dramPreset(GetParam());
  Bench b(c, [&](PhaseRecorder& cpu) {
    cpu.send(false, at(c, 0, 0), c.burstBytes());
    cpu.waitForResponses();
    cpu.send(true, at(c, 1, 0), c.burstBytes());
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  ASSERT_EQ(b.cpu.events.size(), 6u);
  const std::vector<std::string> phases = {"BEGIN_REQ", "END_REQ", "BEGIN_RESP"};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(b.cpu.events[i].phase, phases[i % 3]) << i;
  // The request is taken at once; the response comes when the data's last beat ends: ACT
  // at the arrival, the column command tRCD later, data tCL (tCWL) after it for a burst.
  EXPECT_EQ(b.cpu.timeOf(0, "END_REQ"), sc_core::SC_ZERO_TIME);
  const sc_core::sc_time read_done = b.dram.cyclesToTime(c.t.tRCD + c.t.tCL + c.burstCycles());
  EXPECT_EQ(b.cpu.timeOf(0, "BEGIN_RESP"), read_done);
  const sc_core::sc_time write_start = b.cpu.timeOf(1, "BEGIN_REQ");
  EXPECT_EQ(write_start, read_done);
  EXPECT_EQ(b.cpu.timeOf(1, "END_REQ"), write_start);
  // Another bank, idle: a row miss again, tRRD after the first ACT long passed.
  const std::uint64_t arrival = b.dram.cycleAt(write_start);
  EXPECT_EQ(b.cpu.timeOf(1, "BEGIN_RESP"),
            b.dram.cyclesToTime(arrival + c.t.tRCD + c.t.tCWL + c.burstCycles()));
  EXPECT_TRUE(b.cpu.payload(0).is_response_ok());
  EXPECT_EQ(b.dram.bytesRead(TrafficClass::Other), c.burstBytes());
  EXPECT_EQ(b.dram.bytesWritten(TrafficClass::Other), c.burstBytes());
}

INSTANTIATE_TEST_SUITE_P(Presets, DramAtPreset, testing::ValuesIn(config::dramPresetNames()));

// ddr-2004's timings, which the hand computations below use.
config::DramConfig ddr2004(config::DramScheduler scheduler, std::uint32_t queue_depth = 16) {
  config::DramConfig c = *config::dramPreset("ddr-2004");
  EXPECT_EQ(c.t.tRCD, 6u);
  EXPECT_EQ(c.t.tCL, 6u);
  EXPECT_EQ(c.t.tRP, 6u);
  EXPECT_EQ(c.t.tRAS, 15u);
  EXPECT_EQ(c.t.tRRD, 3u);
  EXPECT_EQ(c.burstCycles(), 2u);
  c.scheduler = scheduler;
  c.queue_depth = queue_depth;
  c.write_drain_high = std::min(c.write_drain_high, queue_depth);
  c.write_drain_low = std::min(c.write_drain_low, c.write_drain_high - 1);
  return c;
}

// A (bank 0, row 0), B (bank 0, row 1), C (bank 0, row 0), all at time 0.
void rowConflictPattern(PhaseRecorder& cpu, const config::DramConfig& c) {
  cpu.send(false, at(c, 0, 0), 32);
  cpu.send(false, at(c, 0, 1), 32);
  cpu.send(false, at(c, 0, 0) + 32, 32);
  cpu.waitForResponses();
}

TEST(DramAt, FrFcfsServesTheRowHitBeforeTheOlderConflict) {
  const config::DramConfig c = ddr2004(config::DramScheduler::FrFcfs);
  Bench b(c, [&](PhaseRecorder& cpu) { rowConflictPattern(cpu, c); });
  sc_core::sc_start();
  // A: ACT 0, RD 6, data to 14; bank ready at 7. C hits the open row: RD 8 (A's burst
  // ends its column at 8), data to 16. B: PRE at tRAS = 15, ACT 21, RD 27, data to 35.
  EXPECT_EQ(b.cpu.responseOrder(), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(b.cpu.timeOf(0, "BEGIN_RESP"), b.dram.cyclesToTime(14));
  EXPECT_EQ(b.cpu.timeOf(2, "BEGIN_RESP"), b.dram.cyclesToTime(16));
  EXPECT_EQ(b.cpu.timeOf(1, "BEGIN_RESP"), b.dram.cyclesToTime(35));
  EXPECT_EQ(b.dram.controller()->reordered(), 1u);
  EXPECT_EQ(b.dram.timing().totals().row_conflicts, 1u);
}

TEST(DramAt, FcfsServesThePatternInArrivalOrder) {
  const config::DramConfig c = ddr2004(config::DramScheduler::Fcfs);
  Bench b(c, [&](PhaseRecorder& cpu) { rowConflictPattern(cpu, c); });
  sc_core::sc_start();
  // A as above; B at 7: PRE 15, ACT 21, RD 27, data to 35; bank ready at 28. C conflicts
  // with row 1: PRE at ACT + tRAS = 36, ACT 42, RD 48, data to 56.
  EXPECT_EQ(b.cpu.responseOrder(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(b.cpu.timeOf(0, "BEGIN_RESP"), b.dram.cyclesToTime(14));
  EXPECT_EQ(b.cpu.timeOf(1, "BEGIN_RESP"), b.dram.cyclesToTime(35));
  EXPECT_EQ(b.cpu.timeOf(2, "BEGIN_RESP"), b.dram.cyclesToTime(56));
  EXPECT_EQ(b.dram.controller()->reordered(), 0u);
  EXPECT_EQ(b.dram.timing().totals().row_conflicts, 2u);
}

TEST(DramAt, AFullChannelQueueDelaysEndReqUntilAnEntryIsDispatched) {
  const config::DramConfig c = ddr2004(config::DramScheduler::Fcfs, 2);
  Bench b(c, [&](PhaseRecorder& cpu) {
    for (std::uint64_t row = 0; row < 4; ++row) cpu.send(false, at(c, 0, row), 32);
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  // Requests 0 and 1 fill the queue at time 0; 0 is dispatched in the next delta, which
  // takes 2 at time 0. Request 3 waits for 1's dispatch: when bank 0 has given 0's column
  // command (cycle tRCD = 6), at cycle 7.
  EXPECT_EQ(b.cpu.timeOf(0, "END_REQ"), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(1, "END_REQ"), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(2, "END_REQ"), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(3, "END_REQ"), b.dram.cyclesToTime(7));
  EXPECT_EQ(b.cpu.responseOrder(), (std::vector<int>{0, 1, 2, 3}));
  const auto stats = b.dram.statistics();
  const auto delayed = std::find_if(
      stats.begin(), stats.end(), [](const Statistic& s) { return s.name == "requests_delayed"; });
  ASSERT_NE(delayed, stats.end());
  EXPECT_EQ(delayed->value, 2.0);  // requests 2 and 3
}

TEST(DramAt, FrFcfsServesAReadBeforeAnOlderWrite) {
  const config::DramConfig c = ddr2004(config::DramScheduler::FrFcfs);
  Bench b(c, [&](PhaseRecorder& cpu) {
    cpu.send(false, at(c, 0, 0), 32);       // opens the row; the bank is busy until cycle 7
    cpu.send(true, at(c, 0, 0) + 32, 32);   // a row hit, queued
    cpu.send(false, at(c, 0, 0) + 64, 32);  // a row hit too, younger
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  // The read: RD at 8 (the first burst ends its column at 8), data to 16. The write: WR
  // when its data can follow on the bus, at 15 (tCWL 1), data to 18.
  EXPECT_EQ(b.cpu.responseOrder(), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(b.cpu.timeOf(2, "BEGIN_RESP"), b.dram.cyclesToTime(16));
  EXPECT_EQ(b.cpu.timeOf(1, "BEGIN_RESP"), b.dram.cyclesToTime(18));
  EXPECT_EQ(b.dram.controller()->drains(), 0u);
}

TEST(DramAt, FrFcfsDrainsWritesFromTheHighWatermarkToTheLow) {
  config::DramConfig c = ddr2004(config::DramScheduler::FrFcfs);
  c.write_drain_high = 2;
  c.write_drain_low = 1;
  Bench b(c, [&](PhaseRecorder& cpu) {
    cpu.send(false, at(c, 0, 0), 32);
    cpu.send(true, at(c, 0, 0) + 32, 32);
    cpu.send(true, at(c, 0, 0) + 64, 32);
    cpu.send(false, at(c, 0, 0) + 96, 32);
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  // All four are queued at cycle 0: two writes reach the high watermark, so the oldest
  // write goes before the older read; one write left is the low watermark, the drain stops,
  // and both reads go before the last write.
  EXPECT_EQ(b.cpu.responseOrder(), (std::vector<int>{1, 0, 3, 2}));
  EXPECT_EQ(b.dram.controller()->drains(), 1u);
}

}  // namespace
}  // namespace hsvsim::mem
