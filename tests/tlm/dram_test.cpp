// The DRAM TLM target: annotated delays equal to the timing model's, debug transport,
// DMI grant and invalidation, sparse backing store, traffic accounting, and each refusal
// with its TLM error response and warning.

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "support/scripted_initiator.h"
#include "support/systemc_test_main.h"
#include "tlm/dram.h"

namespace hsvsim::mem {
namespace {

using test::ScriptedInitiator;

struct Bench {
  explicit Bench(ScriptedInitiator::Script script,
                 const config::DramConfig& config = *config::dramPreset("ddr-2004"))
      : dram("dram", config), cpu("cpu", std::move(script)) {
    cpu.socket.bind(dram.target_socket);
  }
  Dram dram;
  ScriptedInitiator cpu;
};

TEST(Dram, AnnotatedDelaysAreTheTimingModelsCycles) {
  const config::DramConfig c = *config::dramPreset("ddr-2004");
  std::vector<sc_core::sc_time> delays;
  Bench bench([&](ScriptedInitiator& cpu) {
    std::vector<unsigned char> data(32);
    sc_core::sc_time local = sc_core::SC_ZERO_TIME;
    for (int i = 0; i < 3; ++i) {
      const auto r =
          cpu.transact(::tlm::TLM_READ_COMMAND, 32u * static_cast<unsigned>(i), data, local);
      ASSERT_EQ(r.status, ::tlm::TLM_OK_RESPONSE);
      delays.push_back(r.delay);
      local = r.delay;  // temporal decoupling: the next request starts when this one ends
    }
  });
  sc_core::sc_start();
  ASSERT_EQ(delays.size(), 3u);
  const std::uint64_t miss = c.t.tRCD + c.t.tCL + c.burstCycles();
  EXPECT_EQ(delays[0], bench.dram.cyclesToTime(miss));
  EXPECT_EQ(delays[1], bench.dram.cyclesToTime(miss + c.t.tCL + c.burstCycles()));
  EXPECT_EQ(delays[2], bench.dram.cyclesToTime(miss + 2 * (c.t.tCL + c.burstCycles())));
  EXPECT_EQ(bench.dram.timing().totals().row_hits, 2u);
}

// Loosely timed under fr-fcfs a write is queued (tlm/dram_write_queue.h): acknowledged
// without its row's activation, served when the frame's end drains the queue.
TEST(Dram, FrFcfsQueuesWritesUntilADrain) {
  const config::DramConfig c = *config::dramPreset("ddr-2004");
  ASSERT_EQ(c.scheduler, config::DramScheduler::FrFcfs);
  sc_core::sc_time delay, drained;
  std::uint64_t served_before_drain = 0;
  Bench bench([&](ScriptedInitiator& cpu) {
    std::vector<unsigned char> data(32, 7);
    delay = cpu.transact(::tlm::TLM_WRITE_COMMAND, 0, data, sc_core::SC_ZERO_TIME).delay;
    served_before_drain = bench.dram.timing().totals().bursts_written;
    drained = bench.dram.drainWrites(sc_core::sc_time_stamp());
  });
  sc_core::sc_start();
  EXPECT_EQ(delay, bench.dram.cyclesToTime(c.t.tCWL + c.burstCycles()));
  EXPECT_EQ(served_before_drain, 0u);
  EXPECT_EQ(drained, bench.dram.cyclesToTime(c.t.tRCD + c.t.tCWL + c.burstCycles()));
  EXPECT_EQ(bench.dram.timing().totals().bursts_written, 1u);
}

// Under fcfs nothing overtakes: a write is served when it comes, as a read is.
TEST(Dram, FcfsServesAWriteAtOnce) {
  config::DramConfig c = *config::dramPreset("ddr-2004");
  c.scheduler = config::DramScheduler::Fcfs;
  sc_core::sc_time delay, drained;
  Bench bench(
      [&](ScriptedInitiator& cpu) {
        std::vector<unsigned char> data(32, 7);
        delay = cpu.transact(::tlm::TLM_WRITE_COMMAND, 0, data, sc_core::SC_ZERO_TIME).delay;
        drained = bench.dram.drainWrites(sc_core::sc_time_stamp());
      },
      c);
  sc_core::sc_start();
  EXPECT_EQ(delay, bench.dram.cyclesToTime(c.t.tRCD + c.t.tCWL + c.burstCycles()));
  EXPECT_EQ(drained, sc_core::SC_ZERO_TIME) << "nothing queued";
  EXPECT_EQ(bench.dram.timing().totals().bursts_written, 1u);
}

TEST(Dram, DataWrittenReadsBackThroughDebugWithoutTime) {
  std::vector<unsigned char> seen(64);
  sc_core::sc_time before, after;
  Bench bench([&](ScriptedInitiator& cpu) {
    std::vector<unsigned char> data(64);
    for (int i = 0; i < 64; ++i) data[i] = static_cast<unsigned char>(i * 3 + 1);
    cpu.transact(::tlm::TLM_WRITE_COMMAND, 0x10000 - 32, data, sc_core::SC_ZERO_TIME,
                 TrafficClass::Stencil);
    before = sc_core::sc_time_stamp();
    EXPECT_EQ(cpu.debugTransport(::tlm::TLM_READ_COMMAND, 0x10000 - 32, seen), 64u);
    after = sc_core::sc_time_stamp();
  });
  sc_core::sc_start();
  for (int i = 0; i < 64; ++i) EXPECT_EQ(seen[i], static_cast<unsigned char>(i * 3 + 1)) << i;
  EXPECT_EQ(before, after);
  EXPECT_EQ(bench.dram.bytesWritten(TrafficClass::Stencil), 64u);
  EXPECT_EQ(bench.dram.bytesRead(TrafficClass::Stencil), 0u);
  // The write crossed a page boundary: two pages, nothing else.
  EXPECT_EQ(bench.dram.memory().pagesAllocated(), 2u);
}

TEST(Dram, UnwrittenMemoryReadsZeroAndAllocatesNothing) {
  std::vector<unsigned char> data(4096, 0xAA);
  Bench bench(
      [&](ScriptedInitiator& cpu) { cpu.transact(::tlm::TLM_READ_COMMAND, 200u << 20, data); });
  sc_core::sc_start();
  for (unsigned char b : data) ASSERT_EQ(b, 0);
  EXPECT_EQ(bench.dram.memory().pagesAllocated(), 0u);
}

TEST(Dram, DmiGrantsAPageWithLatenciesAndIsInvalidatedOnRelease) {
  const config::DramConfig c = *config::dramPreset("ddr-2004");
  ::tlm::tlm_dmi dmi;
  bool granted = false;
  Bench bench([&](ScriptedInitiator& cpu) {
    ::tlm::tlm_generic_payload p;
    p.set_address(0x12345);
    p.set_read();
    granted = cpu.socket->get_direct_mem_ptr(p, dmi);
    dmi.get_dmi_ptr()[0x12345 - dmi.get_start_address()] = 0x5A;
  });
  sc_core::sc_start();
  ASSERT_TRUE(granted);
  EXPECT_EQ(dmi.get_start_address(), 0x12000u);
  EXPECT_EQ(dmi.get_end_address(), 0x12FFFu);
  EXPECT_TRUE(dmi.is_read_write_allowed());
  EXPECT_EQ(dmi.get_read_latency(), bench.dram.cyclesToTime(c.t.tRCD + c.t.tCL + c.burstCycles()));
  unsigned char byte = 0;
  bench.dram.memory().read(0x12345, &byte, 1);
  EXPECT_EQ(byte, 0x5A) << "DMI writes land in the backing store";
  bench.dram.releaseMemory();
  ASSERT_EQ(bench.cpu.invalidations.size(), 1u);
  EXPECT_EQ(bench.cpu.invalidations[0].first, 0u);
}

struct Refusal {
  const char* name;
  std::function<void(::tlm::tlm_generic_payload&)> customize;
  std::uint64_t address;
  ::tlm::tlm_response_status expected;
};

class DramRefusal : public testing::TestWithParam<int> {};

const std::vector<Refusal>& refusals() {
  static unsigned char enables[4] = {0xFF, 0, 0xFF, 0};
  static const std::vector<Refusal> r = {
      {"byte enables", [](auto& p) { p.set_byte_enable_ptr(enables), p.set_byte_enable_length(4); },
       0, ::tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE},
      {"streaming", [](auto& p) { p.set_streaming_width(4); }, 0, ::tlm::TLM_BURST_ERROR_RESPONSE},
      {"ignore command", [](auto& p) { p.set_command(::tlm::TLM_IGNORE_COMMAND); }, 0,
       ::tlm::TLM_COMMAND_ERROR_RESPONSE},
      {"out of range", [](auto&) {}, 256ull << 20, ::tlm::TLM_ADDRESS_ERROR_RESPONSE},
      {"crossing the end", [](auto&) {}, (256ull << 20) - 8, ::tlm::TLM_ADDRESS_ERROR_RESPONSE},
  };
  return r;
}

TEST_P(DramRefusal, RefusesWithTheProperResponseAndAWarning) {
  const Refusal& r = refusals()[static_cast<std::size_t>(GetParam())];
  ::tlm::tlm_response_status status = ::tlm::TLM_INCOMPLETE_RESPONSE;
  test::ExpectedReports expected("dram", sc_core::SC_WARNING);
  Bench bench([&](ScriptedInitiator& cpu) {
    cpu.customize = r.customize;
    std::vector<unsigned char> data(16);
    status = cpu.transact(::tlm::TLM_WRITE_COMMAND, r.address, data).status;
  });
  sc_core::sc_start();
  EXPECT_EQ(status, r.expected) << r.name;
  EXPECT_EQ(bench.dram.refusals(), 1u);
  EXPECT_EQ(bench.dram.memory().pagesAllocated(), 0u) << "nothing written";
}

INSTANTIATE_TEST_SUITE_P(Each, DramRefusal, testing::Range(0, 5));

TEST(Harness, AnUnexpectedWarningFailsTheTest) {
  EXPECT_NONFATAL_FAILURE(SC_REPORT_WARNING("dram", "unexpected"), "SystemC warning [dram]");
}

}  // namespace
}  // namespace hsvsim::mem
