// The cache approximately timed, with scripted initiators in front of the DRAM: a miss
// with every miss register busy waits (END_REQ delayed), two misses to one line merge into
// one DRAM read, a hit is served under a miss, and a write behind a waiting read of the
// same line waits for the fill so that the read sees the older data.

#include <gtest/gtest.h>

#include "support/phase_recorder.h"
#include "support/systemc_test_main.h"
#include "tlm/cache.h"
#include "tlm/dram.h"

namespace hsvsim::mem {
namespace {

using test::PhaseRecorder;

config::CacheConfig smallCache(std::uint32_t mshrs) {
  config::CacheConfig c;
  c.size_bytes = 1024;
  c.line_bytes = 64;
  c.ways = 2;
  c.mshrs = mshrs;
  return c;
}

struct Bench {
  Bench(const config::CacheConfig& config, PhaseRecorder::Script script)
      : cache("cache", config, config::TimingMode::ApproximatelyTimed),
        dram("dram", *config::dramPreset("ddr-2004"), config::TimingMode::ApproximatelyTimed),
        cpu("cpu", std::move(script)) {
    cpu.socket.bind(cache.target_socket);
    cache.initiator_socket.bind(dram.target_socket);
  }
  // A 64-byte fill from an idle ddr-2004 bank: ACT at the arrival, RD 6 and 8 cycles later,
  // the second burst's data ending 16 cycles after the arrival.
  sc_core::sc_time fillFrom(const sc_core::sc_time& t) const {
    return dram.cyclesToTime(dram.cycleAt(t) + 16);
  }
  Cache cache;
  Dram dram;
  PhaseRecorder cpu;
};

TEST(CacheAt, AMissWithEveryRegisterBusyWaitsForTheFill) {
  Bench b(smallCache(1), [](PhaseRecorder& cpu) {
    cpu.send(false, 0x000, 4);
    cpu.send(false, 0x040, 4);  // another line: no register until the first fill is in
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  const sc_core::sc_time fill = b.fillFrom(sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(0, "END_REQ"), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(0, "BEGIN_RESP"), fill + b.cache.cyclesToTime(1));
  EXPECT_EQ(b.cpu.timeOf(1, "END_REQ"), fill);
  EXPECT_EQ(b.cache.stats().requests_delayed, 1u);
  EXPECT_EQ(b.cache.stats().fills, 2u);
}

TEST(CacheAt, TwoMissesToOneLineMergeIntoOneDramRead) {
  Bench b(smallCache(4), [](PhaseRecorder& cpu) {
    cpu.send(false, 0x000, 4);
    cpu.send(false, 0x020, 4);
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  const sc_core::sc_time done = b.fillFrom(sc_core::SC_ZERO_TIME) + b.cache.cyclesToTime(1);
  EXPECT_EQ(b.cpu.timeOf(1, "END_REQ"), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(0, "BEGIN_RESP"), done);
  EXPECT_EQ(b.cpu.timeOf(1, "BEGIN_RESP"), done);
  EXPECT_EQ(b.cache.stats().fills, 1u);
  EXPECT_EQ(b.cache.stats().merged_misses, 1u);
  EXPECT_EQ(b.cache.stats().read_misses, 2u);
  EXPECT_EQ(b.dram.bytesRead(TrafficClass::Other), 64u);
}

TEST(CacheAt, AHitIsServedUnderAMiss) {
  sc_core::sc_time warm;
  Bench b(smallCache(4), [&](PhaseRecorder& cpu) {
    cpu.send(false, 0x040, 4);  // warms line 0x40
    cpu.waitForResponses();
    warm = sc_core::sc_time_stamp();
    cpu.send(false, 0x2000, 4);  // a miss, in an idle bank
    cpu.send(false, 0x044, 4);   // a hit, while the miss is on its way
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  EXPECT_EQ(b.cpu.timeOf(2, "BEGIN_RESP"), warm + b.cache.cyclesToTime(1));
  EXPECT_EQ(b.cpu.timeOf(1, "BEGIN_RESP"), b.fillFrom(warm) + b.cache.cyclesToTime(1));
  EXPECT_EQ(b.cpu.responseOrder(), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(b.cache.stats().read_hits, 1u);
}

TEST(CacheAt, AWriteBehindAWaitingReadOfItsLineWaitsAndTheReadSeesTheOlderData) {
  Bench b(smallCache(4), [](PhaseRecorder& cpu) {
    cpu.send(false, 0x000, 4);
    cpu.send(true, 0x000, 4);  // same bytes: must not reach the read
    cpu.waitForResponses();
  });
  sc_core::sc_start();
  const sc_core::sc_time fill = b.fillFrom(sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.cpu.timeOf(1, "END_REQ"), fill);
  const unsigned char* read = b.cpu.payload(0).get_data_ptr();
  EXPECT_EQ(std::vector<unsigned char>(read, read + 4), std::vector<unsigned char>(4, 0));
  // The write landed after the fill: the line holds it.
  std::vector<unsigned char> now(4);
  ::tlm::tlm_generic_payload p;
  p.set_read();
  p.set_address(0);
  p.set_data_ptr(now.data());
  p.set_data_length(4);
  p.set_streaming_width(4);
  b.cpu.socket->transport_dbg(p);
  EXPECT_EQ(now, std::vector<unsigned char>(4, 0x5a));
}

}  // namespace
}  // namespace hsvsim::mem
