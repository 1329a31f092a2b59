// The cache: hit, miss and write-back sequences for direct-mapped and set-associative
// configurations, LRU replacement, write-through and no-write-allocate, flush reaching the
// DRAM, debug transport seeing dirty lines, hit timing, refusals.

#include <gtest/gtest.h>

#include "support/scripted_initiator.h"
#include "support/systemc_test_main.h"
#include "tlm/cache.h"
#include "tlm/dram.h"
#include "tlm/router.h"
#include "tlm/statistics.h"

namespace hsvsim::mem {
namespace {

using test::ScriptedInitiator;

struct Bench {
  Bench(const config::CacheConfig& config, ScriptedInitiator::Script script,
        const config::DramConfig& dram_config = *config::dramPreset("ddr-2004"))
      : cache("cache", config), dram("dram", dram_config), cpu("cpu", std::move(script)) {
    cpu.socket.bind(cache.target_socket);
    cache.initiator_socket.bind(dram.target_socket);
  }
  Cache cache;
  Dram dram;
  ScriptedInitiator cpu;
};

// The sequences below are written for the plain set index (line number modulo sets).
config::CacheConfig directMapped() {
  config::CacheConfig c;
  c.size_bytes = 256;  // 4 sets of one 64-byte line
  c.line_bytes = 64;
  c.ways = 1;
  c.xor_sets = false;
  return c;
}

void read(ScriptedInitiator& c, std::uint64_t address, unsigned length = 4) {
  std::vector<unsigned char> x(length);
  ASSERT_EQ(c.transact(::tlm::TLM_READ_COMMAND, address, x).status, ::tlm::TLM_OK_RESPONSE);
}

void write(ScriptedInitiator& c, std::uint64_t address, unsigned char value, unsigned length = 4) {
  std::vector<unsigned char> x(length, value);
  ASSERT_EQ(c.transact(::tlm::TLM_WRITE_COMMAND, address, x).status, ::tlm::TLM_OK_RESPONSE);
}

TEST(Cache, DirectMappedHitMissWritebackSequence) {
  Bench b(directMapped(), [](ScriptedInitiator& c) {
    read(c, 0x000);      // miss, fill
    read(c, 0x004);      // hit
    read(c, 0x100);      // same set: miss, evicts the clean line
    write(c, 0x104, 7);  // hit, dirty
    read(c, 0x008);      // miss: writes 0x100 back, fills 0x000
    write(c, 0x040, 9);  // other set: miss, fill, dirty
  });
  sc_core::sc_start();
  const CacheStats& s = b.cache.stats();
  EXPECT_EQ(s.read_hits, 1u);
  EXPECT_EQ(s.read_misses, 3u);
  EXPECT_EQ(s.write_hits, 1u);
  EXPECT_EQ(s.write_misses, 1u);
  EXPECT_EQ(s.fills, 4u);
  EXPECT_EQ(s.writebacks, 1u);
  EXPECT_EQ(s.memory_bytes_read, 4u * 64);
  EXPECT_EQ(s.memory_bytes_written, 64u);
  unsigned char byte = 0;
  b.dram.memory().read(0x104, &byte, 1);
  EXPECT_EQ(byte, 7) << "the written-back line reached the DRAM";
  b.dram.memory().read(0x040, &byte, 1);
  EXPECT_EQ(byte, 0) << "the dirty line is still only in the cache";
}

// Loosely timed, a dirty victim's write-back holds a write-buffer entry until memory has it:
// with none free, the miss waits. Three whole-line writes to one set at the same time, each
// evicting the dirty line before it; the third finds the one entry still taken.
sc_core::sc_time thirdWriteDelay(std::uint32_t write_buffer, sc_core::sc_time& write_back_time) {
  config::CacheConfig c = directMapped();
  c.write_buffer = write_buffer;
  config::DramConfig d = *config::dramPreset("ddr-2004");
  d.scheduler = config::DramScheduler::Fcfs;  // a write is answered when its data is in
  sc_core::sc_time third;
  Bench b(
      c,
      [&](ScriptedInitiator& cpu) {
        std::vector<unsigned char> line(64, 1);
        for (std::uint64_t address : {0x000, 0x100}) {
          ASSERT_EQ(cpu.transact(::tlm::TLM_WRITE_COMMAND, address, line).status,
                    ::tlm::TLM_OK_RESPONSE);
        }
        third = cpu.transact(::tlm::TLM_WRITE_COMMAND, 0x000, line).delay;
      },
      d);
  sc_core::sc_start();
  EXPECT_EQ(b.cache.stats().writebacks, 2u);
  write_back_time = b.dram.cyclesToTime(d.t.tRCD + d.t.tCWL + 2 * d.burstCycles());
  return third;
}

TEST(Cache, LooselyTimedWriteBackWaitsForAFreeWriteBufferEntry) {
  sc_core::sc_time write_back;
  const sc_core::sc_time one_entry = thirdWriteDelay(1, write_back);
  EXPECT_GE(one_entry, write_back) << "the miss waited for the first write-back";
}

TEST(Cache, LooselyTimedWriteBackWithAFreeEntryDoesNotWait) {
  sc_core::sc_time write_back;
  const sc_core::sc_time two_entries = thirdWriteDelay(2, write_back);
  EXPECT_LT(two_entries, write_back) << "a free entry: only the hit time";
}

TEST(Cache, XorSetIndexSpreadsLinesAWaySizeApartAndWritesBackToTheirAddress) {
  config::CacheConfig c = directMapped();
  c.xor_sets = true;
  Bench b(c, [](ScriptedInitiator& i) {
    read(i, 0x000);      // line 0, tag 0 -> set 0: miss
    read(i, 0x100);      // line 4, tag 1 -> set 0 ^ 1 = 1: miss (set 0 with a plain index)
    read(i, 0x000);      // hit
    write(i, 0x104, 7);  // hit, dirty
    read(i, 0x040);      // line 1, tag 0 -> set 1: miss, writes 0x100 back
    read(i, 0x100);      // miss
  });
  sc_core::sc_start();
  const CacheStats& s = b.cache.stats();
  EXPECT_EQ(s.read_hits, 1u);
  EXPECT_EQ(s.read_misses, 4u);
  EXPECT_EQ(s.write_hits, 1u);
  EXPECT_EQ(s.writebacks, 1u);
  unsigned char byte = 0;
  b.dram.memory().read(0x104, &byte, 1);
  EXPECT_EQ(byte, 7) << "the written-back line went to its own address";
}

TEST(Cache, TwoWayLruEvictsTheLeastRecentlyUsed) {
  config::CacheConfig c = directMapped();
  c.ways = 2;  // 2 sets of 2 ways
  Bench b(c, [](ScriptedInitiator& i) {
    read(i, 0x000);  // A -> set 0
    read(i, 0x080);  // B -> set 0
    read(i, 0x000);  // A hit: B is now least recently used
    read(i, 0x100);  // C -> set 0, evicts B
    read(i, 0x000);  // A hit
    read(i, 0x080);  // B miss
  });
  sc_core::sc_start();
  EXPECT_EQ(b.cache.stats().read_hits, 2u);
  EXPECT_EQ(b.cache.stats().read_misses, 4u);
}

TEST(Cache, FlushedDataReadsBackThroughDebugTransportAtTheDram) {
  // The cache and a debug initiator share the DRAM through a router, so that the debug
  // reads reach the DRAM directly.
  MemoryMap map;
  map.add({"all", 0, 1 << 20, 0});
  Router router("router", map);
  Cache cache("cache", directMapped());
  Dram dram("dram", *config::dramPreset("ddr-2004"));
  std::vector<unsigned char> before(16), after(16);
  auto dbgRead = [](ScriptedInitiator& i, std::vector<unsigned char>& out) {
    EXPECT_EQ(i.debugTransport(::tlm::TLM_READ_COMMAND, 0x10, out), 16u);
  };
  ScriptedInitiator cpu("cpu", [&](ScriptedInitiator& i) { write(i, 0x10, 0x5A, 16); });
  ScriptedInitiator debug("debug", [&](ScriptedInitiator& i) {
    sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
    dbgRead(i, before);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    cache.flush(delay);
    EXPECT_GT(delay, sc_core::SC_ZERO_TIME);
    dbgRead(i, after);
  });
  cpu.socket.bind(cache.target_socket);
  cache.initiator_socket.bind(router.target_socket);
  debug.socket.bind(router.target_socket);
  router.initiator_socket.bind(dram.target_socket);
  sc_core::sc_start();
  for (unsigned char v : before) EXPECT_EQ(v, 0) << "not yet written back";
  for (unsigned char v : after) EXPECT_EQ(v, 0x5A);
  EXPECT_EQ(cache.stats().writebacks, 1u);
}

TEST(Cache, DebugTransportSeesDirtyLinesAndUpdatesThem) {
  std::vector<unsigned char> seen(8);
  Bench b(directMapped(), [&](ScriptedInitiator& i) {
    write(i, 0x20, 0x33, 8);
    i.debugTransport(::tlm::TLM_READ_COMMAND, 0x20, seen);
    std::vector<unsigned char> four = {1, 2, 3, 4};
    i.debugTransport(::tlm::TLM_WRITE_COMMAND, 0x20, four);
    read(i, 0x20);
  });
  sc_core::sc_start();
  for (unsigned char v : seen) EXPECT_EQ(v, 0x33);
  unsigned char byte = 0;
  b.dram.memory().read(0x21, &byte, 1);
  EXPECT_EQ(byte, 2) << "debug writes go through to memory";
  sc_core::sc_time delay;
  b.cache.flush(delay);
  b.dram.memory().read(0x21, &byte, 1);
  EXPECT_EQ(byte, 2) << "and update the cached copy, which the flush writes back";
}

TEST(Cache, WriteThroughNoAllocateSendsWritesToMemory) {
  config::CacheConfig c = directMapped();
  c.write_back = false;
  c.write_allocate = false;
  Bench b(c, [](ScriptedInitiator& i) {
    write(i, 0x000, 1);  // miss, not allocated: straight to memory
    read(i, 0x000);      // miss, fill
    write(i, 0x000, 2);  // hit: cache and memory
  });
  sc_core::sc_start();
  EXPECT_EQ(b.cache.stats().fills, 1u);
  EXPECT_EQ(b.cache.stats().memory_bytes_written, 8u);
  unsigned char byte = 0;
  b.dram.memory().read(0x000, &byte, 1);
  EXPECT_EQ(byte, 2);
}

TEST(Cache, HitCostsItsCyclesAndAMissAddsTheFill) {
  sc_core::sc_time miss, hit;
  Bench b(directMapped(), [&](ScriptedInitiator& i) {
    std::vector<unsigned char> x(4);
    miss = i.transact(::tlm::TLM_READ_COMMAND, 0, x).delay;
    hit = i.transact(::tlm::TLM_READ_COMMAND, 4, x).delay;
  });
  sc_core::sc_start();
  const config::DramConfig d = *config::dramPreset("ddr-2004");
  EXPECT_EQ(hit, b.cache.cyclesToTime(1));
  // A row miss of a 64-byte line: two bursts.
  EXPECT_EQ(miss, b.dram.cyclesToTime(b.dram.cycleAt(b.cache.cyclesToTime(1)) + d.t.tRCD + d.t.tCL +
                                      2 * d.burstCycles()));
}

TEST(Cache, RefusesByteEnables) {
  ::tlm::tlm_response_status status = ::tlm::TLM_OK_RESPONSE;
  test::ExpectedReports expected("cache", sc_core::SC_WARNING);
  Bench b(directMapped(), [&](ScriptedInitiator& i) {
    static unsigned char enables[4] = {0xFF, 0, 0, 0};
    i.customize = [](auto& p) {
      p.set_byte_enable_ptr(enables);
      p.set_byte_enable_length(4);
    };
    std::vector<unsigned char> x(4);
    status = i.transact(::tlm::TLM_WRITE_COMMAND, 0, x).status;
  });
  sc_core::sc_start();
  EXPECT_EQ(status, ::tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
}

TEST(Cache, StatisticsCountBytesPerClassAtTheCacheAndTheDram) {
  Bench b(directMapped(), [](ScriptedInitiator& i) {
    std::vector<unsigned char> x(16);
    i.transact(::tlm::TLM_READ_COMMAND, 0x000, x, sc_core::SC_ZERO_TIME, TrafficClass::Psv);
    i.transact(::tlm::TLM_WRITE_COMMAND, 0x100, x, sc_core::SC_ZERO_TIME, TrafficClass::Psv);
  });
  sc_core::sc_start();
  const auto entry = [&](const std::string& module, const std::string& name) {
    StatisticsSource& source = module == "cache" ? static_cast<StatisticsSource&>(b.cache) : b.dram;
    for (const Statistic& s : source.statistics()) {
      if (s.name == name) return s;
    }
    ADD_FAILURE() << module << " has no statistic " << name;
    return Statistic{};
  };
  const auto value = [&](const std::string& module, const std::string& name) {
    return entry(module, name).value;
  };
  EXPECT_EQ(value("cache", "bytes_read.psv"), 16.0);
  EXPECT_EQ(value("cache", "bytes_written.psv"), 16.0);
  // The cache filled two lines (the write allocates) with psv traffic.
  EXPECT_EQ(value("dram", "bytes_read.psv"), 128.0);
  // Two lines 256 bytes apart, in two channels (the 256-byte interleave), two 32-byte
  // bursts each: the first burst of each opens its row.
  EXPECT_EQ(value("dram", "row_misses"), 2.0);
  EXPECT_EQ(value("dram", "row_hits"), 2.0);
  EXPECT_EQ(value("dram", "bytes"), 128.0);
  EXPECT_GT(value("dram", "bandwidth_peak"), 2.3e10);
  EXPECT_EQ(entry("dram", "bandwidth_peak").kind, StatisticKind::Constant);
  EXPECT_EQ(entry("dram", "row_hits").unit, "bursts");
  EXPECT_FALSE(entry("cache", "fills").description.empty());
}

TEST(Cache, ClosingAFrameRestartsItsCountsAndKeepsTheRunsForTheWaves) {
  Bench b(directMapped(), [](ScriptedInitiator& i) {
    std::vector<unsigned char> x(16);
    i.transact(::tlm::TLM_READ_COMMAND, 0x000, x, sc_core::SC_ZERO_TIME, TrafficClass::Psv);
  });
  sc_core::sc_start();
  b.cache.closeFrame();
  b.dram.closeFrame();
  EXPECT_EQ(b.cache.stats().read_misses, 0u);
  EXPECT_EQ(b.cache.runStats().read_misses, 1u);
  EXPECT_EQ(b.dram.bytesRead(TrafficClass::Psv), 0u);
  EXPECT_EQ(b.dram.runBytesRead(TrafficClass::Psv), 64u);
  EXPECT_EQ(b.dram.timing().totals().row_misses, 0u);
  EXPECT_EQ(b.dram.timing().runTotals().row_misses, 1u);
  for (const Statistic& s : b.dram.statistics()) {
    if (s.kind == StatisticKind::Sum) {
      EXPECT_EQ(s.value, 0.0) << s.name;
    }
  }
}

TEST(Cache, InvalidateDropsLinesWithoutWritingThemBack) {
  Bench b(directMapped(), [](ScriptedInitiator& i) { write(i, 0x0, 0x77); });
  sc_core::sc_start();
  b.cache.invalidate();
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  b.cache.flush(delay);
  EXPECT_EQ(b.cache.stats().writebacks, 0u);
  EXPECT_EQ(delay, sc_core::SC_ZERO_TIME);
  unsigned char byte = 1;
  b.dram.memory().read(0x0, &byte, 1);
  EXPECT_EQ(byte, 0);
}

TEST(PayloadPool, RecyclesPayloadsAndTheirExtension) {
  PayloadPool pool;
  ::tlm::tlm_generic_payload* first = pool.acquire(TrafficClass::Stencil);
  EXPECT_EQ(trafficClassOf(*first), TrafficClass::Stencil);
  first->release();
  for (int i = 0; i < 1000; ++i) {
    ::tlm::tlm_generic_payload* p = pool.acquire(TrafficClass::Depth);
    EXPECT_EQ(p, first);
    EXPECT_EQ(trafficClassOf(*p), TrafficClass::Depth);
    EXPECT_EQ(p->get_response_status(), ::tlm::TLM_INCOMPLETE_RESPONSE);
    p->release();
  }
  EXPECT_EQ(pool.allocated(), 1u);
  ::tlm::tlm_generic_payload* a = pool.acquire(TrafficClass::Psv);
  ::tlm::tlm_generic_payload* b = pool.acquire(TrafficClass::Psv);
  EXPECT_NE(a, b);
  a->release();
  b->release();
  EXPECT_EQ(pool.allocated(), 2u);
  EXPECT_EQ(pool.available(), 2u);
}

TEST(CacheConfig, ValidationNamesTheKey) {
  config::CacheConfig c;
  c.size_bytes = 3000;
  const auto problems = validate(c, "cache.psv");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("cache.psv.size_bytes:", 0), 0u);
}

}  // namespace
}  // namespace hsvsim::mem
