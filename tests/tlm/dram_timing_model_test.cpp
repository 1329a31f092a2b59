// DramTimingModel: exact cycles of row hits, misses and conflicts on every preset,
// computed here from the preset's timings; refresh; tFAW; streaming bandwidth against the
// analytic expectation; contention and determinism.

#include <random>

#include <gtest/gtest.h>

#include "tlm/dram_timing_model.h"

namespace hsvsim::mem {
namespace {

config::DramConfig preset(const std::string& name) {
  auto c = config::dramPreset(name);
  EXPECT_TRUE(c.has_value()) << name;
  return *c;
}

// The address of (row, bank, channel, column) under the documented mapping.
std::uint64_t addressOf(const config::DramConfig& c, std::uint64_t row, std::uint32_t bank,
                        std::uint32_t channel, std::uint32_t column) {
  return ((row * c.banks + bank) * c.channels + channel) * c.row_bytes +
         std::uint64_t{column} * c.burstBytes();
}

class DramPresetTest : public testing::TestWithParam<std::string> {};

TEST_P(DramPresetTest, PresetIsValidAndMatchesItsPeakBandwidth) {
  const config::DramConfig c = preset(GetParam());
  EXPECT_TRUE(validate(c).empty());
  EXPECT_FALSE(c.source.empty());
  EXPECT_DOUBLE_EQ(c.peakBytesPerSecond(),
                   c.channels * (c.bus_bits / 8.0) * c.data_rate * c.clock_mhz * 1e6);
}

TEST_P(DramPresetTest, DecodeFollowsTheDocumentedMapping) {
  config::DramConfig c = preset(GetParam());
  c.channel_interleave_bytes = 0;  // channels a whole row apart, as addressOf lays them
  const DramTimingModel m(c);
  const DramAddress a = m.decode(addressOf(c, 5, c.banks - 1, c.channels - 1, 3) + 7);
  EXPECT_EQ(a.row, 5u);
  EXPECT_EQ(a.bank, c.banks - 1);
  EXPECT_EQ(a.channel, c.channels - 1);
  EXPECT_EQ(a.column, 3u);
}

TEST_P(DramPresetTest, ChannelsInterleaveByTheConfiguredChunk) {
  config::DramConfig c = preset(GetParam());
  c.channel_interleave_bytes = 4 * c.burstBytes();
  ASSERT_TRUE(validate(c).empty());
  const DramTimingModel m(c);
  const std::uint64_t chunk = c.channel_interleave_bytes;
  const std::uint64_t chunks_per_row = c.row_bytes / chunk;
  // The next chunk is the next channel's; after every channel, the same row's next chunk.
  EXPECT_EQ(m.decode(chunk).channel, 1u % c.channels);
  const DramAddress second = m.decode(c.channels * chunk + c.burstBytes());
  EXPECT_EQ(second.channel, 0u);
  EXPECT_EQ(second.column, 4u + 1u);
  EXPECT_EQ(second.bank, 0u);
  // A row's worth of chunks in every channel: the next bank.
  const DramAddress next_bank = m.decode(chunks_per_row * c.channels * chunk);
  EXPECT_EQ(next_bank.bank, 1u % c.banks);
  EXPECT_EQ(next_bank.column, 0u);
  EXPECT_EQ(next_bank.row, c.banks == 1 ? 1u : 0u);
  c.channel_interleave_bytes = 3 * c.burstBytes();
  EXPECT_EQ(validate(c).size(), 1u);
}

TEST_P(DramPresetTest, RowMissHitAndConflictTakeTheirTimings) {
  const config::DramConfig c = preset(GetParam());
  const config::DramTimings& t = c.t;
  const std::uint64_t burst = c.burstCycles();
  DramTimingModel m(c);

  // Miss on an idle bank: ACT at 0, read CAS at tRCD, data after tCL for one burst.
  const std::uint64_t miss = t.tRCD + t.tCL + burst;
  EXPECT_EQ(m.access(0, addressOf(c, 0, 0, 0, 0), c.burstBytes(), false), miss);

  // Hit in the open row, arriving when the first burst ends: CAS at once.
  EXPECT_EQ(m.access(miss, addressOf(c, 0, 0, 0, 1), c.burstBytes(), false), miss + t.tCL + burst);

  // Conflict: another row of the same bank. PRE waits for tRAS from the ACT at 0 (and for
  // the last read burst), ACT tRP later, then tRCD and tCL.
  const std::uint64_t arrival = miss + t.tCL + burst;
  const std::uint64_t last_read_cas = miss;
  const std::uint64_t pre = std::max<std::uint64_t>({arrival, t.tRAS, last_read_cas + burst});
  EXPECT_EQ(m.access(arrival, addressOf(c, 1, 0, 0, 0), c.burstBytes(), false),
            pre + t.tRP + t.tRCD + t.tCL + burst);

  const DramChannelStats s = m.totals();
  EXPECT_EQ(s.row_misses, 1u);
  EXPECT_EQ(s.row_hits, 1u);
  EXPECT_EQ(s.row_conflicts, 1u);
}

TEST_P(DramPresetTest, BackToBackBurstsOfOneRowStream) {
  config::DramConfig c = preset(GetParam());
  c.channel_interleave_bytes = 0;
  DramTimingModel m(c);
  // A whole row of one channel in one request: the bursts follow each other on the bus.
  const std::uint64_t bursts = c.row_bytes / c.burstBytes();
  EXPECT_EQ(m.access(0, 0, c.row_bytes, false), c.t.tRCD + c.t.tCL + bursts * c.burstCycles());
}

TEST_P(DramPresetTest, ContentionIsTheWaitBehindOtherRequests) {
  config::DramConfig c = preset(GetParam());
  c.channel_interleave_bytes = 0;
  const config::DramTimings& t = c.t;
  DramTimingModel m(c);
  // Alone in its channel: no contention.
  const std::uint64_t first = m.access(0, 0, c.burstBytes(), false);
  EXPECT_EQ(m.occupancy().residence_cycles, first);
  EXPECT_EQ(m.occupancy().contention_cycles, 0u);
  // Another row of the same bank, arriving at once: alone it would take a row conflict's
  // latency; what it waits beyond that (tRAS of the first row) is contention.
  const std::uint64_t second = m.access(0, addressOf(c, 1, 0, 0, 0), c.burstBytes(), false);
  const std::uint64_t alone = t.tRP + t.tRCD + t.tCL + c.burstCycles();
  ASSERT_GT(second, alone);
  EXPECT_EQ(m.occupancy().residence_cycles, first + second);
  EXPECT_EQ(m.occupancy().contention_cycles, second - alone);
  // A controller's queue is contention too.
  m.addQueueing(5);
  EXPECT_EQ(m.occupancy().contention_cycles, second - alone + 5);
}

TEST_P(DramPresetTest, WriteThenReadPaysTheTurnaround) {
  const config::DramConfig c = preset(GetParam());
  const config::DramTimings& t = c.t;
  DramTimingModel m(c);
  const std::uint64_t write_end = m.access(0, 0, c.burstBytes(), true);
  EXPECT_EQ(write_end, t.tRCD + t.tCWL + c.burstCycles());
  // A read of the same row, issued when the write ends: CAS waits tWTR.
  EXPECT_EQ(m.access(write_end, c.burstBytes(), c.burstBytes(), false),
            write_end + t.tWTR + t.tCL + c.burstCycles());
}

TEST_P(DramPresetTest, RefreshClosesRowsAndBlocksTheChannel) {
  const config::DramConfig c = preset(GetParam());
  const config::DramTimings& t = c.t;
  DramTimingModel m(c);
  m.access(0, 0, c.burstBytes(), false);
  // At the first refresh the open row is closed: a miss after tRFC.
  EXPECT_EQ(m.access(t.tREFI, c.burstBytes(), c.burstBytes(), false),
            t.tREFI + t.tRFC + t.tRCD + t.tCL + c.burstCycles());
  EXPECT_EQ(m.totals().refreshes, 1u);
  EXPECT_EQ(m.totals().row_misses, 2u);
}

TEST_P(DramPresetTest, SequentialStreamReachesPeakLessRowSwitchesAndRefresh) {
  const config::DramConfig c = preset(GetParam());
  DramTimingModel m(c);
  // Requests of one row in every channel and bank, issued back to back by one in-order
  // initiator. Analytic expectation: each request moves banks * channels rows in
  // R = row_bytes / burst_bytes * burst_cycles data cycles per channel per row, after the
  // first ACT's tRCD + tCL (later rows' ACTs overlap earlier data), so
  //   efficiency = banks * R / (banks * R + tRCD + tCL),
  // less the refresh share tRFC / tREFI (and the row switches it forces).
  const std::uint64_t request = std::uint64_t{c.row_bytes} * c.channels * c.banks;
  // Whole bursts per row: the division is exact for every preset.
  const double R =
      static_cast<double>(std::uint64_t{c.row_bytes / c.burstBytes()} * c.burstCycles());
  const double expected = c.banks * R / (c.banks * R + c.t.tRCD + c.t.tCL);
  const double refresh_share = static_cast<double>(c.t.tRFC) / c.t.tREFI;
  std::uint64_t now = 0, bytes = 0;
  while (now < 40ull * c.t.tREFI) {
    now = m.access(now, bytes % c.capacity_bytes, request, false);
    bytes += request;
  }
  const double achieved =
      static_cast<double>(bytes) / (static_cast<double>(now) * c.clockPeriodPs() * 1e-12);
  const double efficiency = achieved / c.peakBytesPerSecond();
  EXPECT_LE(efficiency, expected + 1e-9);
  EXPECT_GE(efficiency, expected - 2.0 * refresh_share - 0.01)
      << "expected " << expected << " less refresh " << refresh_share;
}

TEST_P(DramPresetTest, RandomStreamIsSlowerThanSequential) {
  const config::DramConfig c = preset(GetParam());
  DramTimingModel sequential(c), random(c);
  std::mt19937_64 rng(3);
  std::uint64_t t_seq = 0, t_rand = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    t_seq = sequential.access(t_seq, i * c.burstBytes(), c.burstBytes(), false);
    t_rand = random.access(t_rand, (rng() % (c.capacity_bytes / c.burstBytes())) * c.burstBytes(),
                           c.burstBytes(), false);
  }
  EXPECT_GT(t_rand, t_seq * 2);
  EXPECT_GT(random.totals().row_conflicts, sequential.totals().row_conflicts);
}

TEST_P(DramPresetTest, TwoRequestersOnOneBankTakeLongerThanEitherAlone) {
  const config::DramConfig c = preset(GetParam());
  const std::uint64_t a = addressOf(c, 0, 0, 0, 0), b = addressOf(c, 7, 0, 0, 0);
  DramTimingModel alone_a(c), alone_b(c), both(c);
  const std::uint64_t ta = alone_a.access(0, a, 256, false);
  const std::uint64_t tb = alone_b.access(0, b, 256, false);
  both.access(0, a, 256, false);
  const std::uint64_t tboth = both.access(0, b, 256, false);
  EXPECT_EQ(ta, tb);
  EXPECT_GT(tboth, ta);
  EXPECT_EQ(both.totals().row_conflicts, 1u);
}

TEST_P(DramPresetTest, SameTrafficSameTimes) {
  const config::DramConfig c = preset(GetParam());
  DramTimingModel x(c), y(c);
  std::mt19937_64 r1(9), r2(9);
  for (int i = 0; i < 5000; ++i) {
    const std::uint64_t a1 = r1() % c.capacity_bytes, a2 = r2() % c.capacity_bytes;
    ASSERT_EQ(x.access(static_cast<std::uint64_t>(i) * 5, a1 - a1 % 64, 64, i % 3 == 0),
              y.access(static_cast<std::uint64_t>(i) * 5, a2 - a2 % 64, 64, i % 3 == 0));
  }
  EXPECT_EQ(x.totals().row_hits, y.totals().row_hits);
}

INSTANTIATE_TEST_SUITE_P(Presets, DramPresetTest, testing::Values("ddr-2004", "gddr3", "gddr6"));

TEST(DramTimingModel, FourActivationWindowLimitsActs) {
  config::DramConfig c = *config::dramPreset("gddr6");
  c.t.tRRD = 1;
  DramTimingModel m(c);
  // Five activations on one channel at once: the fifth waits for tFAW after the first.
  for (std::uint32_t bank = 0; bank < 4; ++bank)
    m.access(0, addressOf(c, 0, bank, 0, 0), 32, false);
  const std::uint64_t fifth = m.access(0, addressOf(c, 0, 4, 0, 0), 32, false);
  EXPECT_GE(fifth, c.t.tFAW + c.t.tRCD + c.t.tCL + c.burstCycles());
}

TEST(DramConfig, RulesBetweenKeysNameTheKey) {
  // Each key's own range is the parameter table's (pipeline_config_test); validate() checks
  // the rules between keys.
  config::DramConfig c = *config::dramPreset("ddr-2004");
  c.banks = 3;
  c.burst_length = 3;
  c.t.tRFC = c.t.tREFI;
  const auto problems = validate(c);
  auto names = [&](const std::string& key) {
    for (const auto& p : problems) {
      if (p.rfind(key + ":", 0) == 0) return true;
    }
    return false;
  };
  EXPECT_TRUE(names("dram.burst_length")) << "3 beats are no multiple of DDR's 2";
  EXPECT_TRUE(names("dram.capacity_bytes")) << "3 banks no longer divide the capacity";
  EXPECT_TRUE(names("dram.t.tRFC"));
  EXPECT_EQ(problems.size(), 3u);
  EXPECT_FALSE(config::dramPreset("ddr9").has_value());
}

}  // namespace
}  // namespace hsvsim::mem
