// The router: decoding to the right target, decode misses and region-crossing bursts
// refused with their TLM responses, DMI clipped to the region, invalidations reaching every
// initiator, and two initiators contending for one DRAM bank.

#include <gtest/gtest.h>

#include "support/scripted_initiator.h"
#include "support/systemc_test_main.h"
#include "tlm/dram.h"
#include "tlm/router.h"

namespace hsvsim::mem {
namespace {

using test::ScriptedInitiator;

constexpr std::uint64_t kMiB = 1 << 20;

MemoryMap twoRegions() {
  MemoryMap m;
  m.add({"a", 0, kMiB, 0});
  m.add({"b", kMiB, kMiB, 1});
  return m;
}

std::vector<unsigned char> debugRead(Dram& dram, std::uint64_t address, unsigned length) {
  std::vector<unsigned char> out(length);
  dram.memory().read(address, out.data(), length);
  return out;
}

TEST(Router, DecodesEachRegionToItsTarget) {
  Router router("router", twoRegions());
  Dram d0("d0", *config::dramPreset("ddr-2004")), d1("d1", *config::dramPreset("ddr-2004"));
  ScriptedInitiator cpu("cpu", [](ScriptedInitiator& c) {
    std::vector<unsigned char> x(8, 0x11), y(8, 0x22);
    EXPECT_EQ(c.transact(::tlm::TLM_WRITE_COMMAND, 100, x).status, ::tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(c.transact(::tlm::TLM_WRITE_COMMAND, kMiB + 100, y).status, ::tlm::TLM_OK_RESPONSE);
  });
  cpu.socket.bind(router.target_socket);
  router.initiator_socket.bind(d0.target_socket);
  router.initiator_socket.bind(d1.target_socket);
  sc_core::sc_start();
  EXPECT_EQ(debugRead(d0, 100, 1)[0], 0x11);
  EXPECT_EQ(debugRead(d1, kMiB + 100, 1)[0], 0x22);
  EXPECT_EQ(debugRead(d0, kMiB + 100, 1)[0], 0x00);
  EXPECT_EQ(router.transactions(0), 2u);
}

TEST(Router, RefusesDecodeMissesAndRegionCrossings) {
  Router router("router", twoRegions());
  Dram d0("d0", *config::dramPreset("ddr-2004")), d1("d1", *config::dramPreset("ddr-2004"));
  ::tlm::tlm_response_status miss = ::tlm::TLM_OK_RESPONSE, crossing = ::tlm::TLM_OK_RESPONSE;
  test::ExpectedReports expected("router", sc_core::SC_WARNING);
  ScriptedInitiator cpu("cpu", [&](ScriptedInitiator& c) {
    std::vector<unsigned char> x(16);
    miss = c.transact(::tlm::TLM_READ_COMMAND, 3 * kMiB, x).status;
    crossing = c.transact(::tlm::TLM_READ_COMMAND, kMiB - 8, x).status;
  });
  cpu.socket.bind(router.target_socket);
  router.initiator_socket.bind(d0.target_socket);
  router.initiator_socket.bind(d1.target_socket);
  sc_core::sc_start();
  EXPECT_EQ(miss, ::tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(crossing, ::tlm::TLM_BURST_ERROR_RESPONSE);
  EXPECT_EQ(router.decodeErrors(), 2u);
  EXPECT_EQ(expected.count(), 2);
}

TEST(Router, ClipsDmiToTheRegionAndForwardsInvalidations) {
  MemoryMap m;
  m.add({"small", 0x1000, 0x800, 0});
  Router router("router", m);
  Dram dram("dram", *config::dramPreset("ddr-2004"));
  ::tlm::tlm_dmi dmi;
  bool granted = false;
  ScriptedInitiator a("a", [&](ScriptedInitiator& c) {
    ::tlm::tlm_generic_payload p;
    p.set_address(0x1100);
    p.set_read();
    granted = c.socket->get_direct_mem_ptr(p, dmi);
  });
  ScriptedInitiator b("b", [](ScriptedInitiator&) {});
  a.socket.bind(router.target_socket);
  b.socket.bind(router.target_socket);
  router.initiator_socket.bind(dram.target_socket);
  sc_core::sc_start();
  ASSERT_TRUE(granted);
  EXPECT_EQ(dmi.get_start_address(), 0x1000u);
  EXPECT_EQ(dmi.get_end_address(), 0x17FFu);
  dram.releaseMemory();
  EXPECT_EQ(a.invalidations.size(), 1u);
  EXPECT_EQ(b.invalidations.size(), 1u);
}

TEST(Router, TwoInitiatorsOnOneBankTakeLongerThanEitherAlone) {
  const config::DramConfig c = *config::dramPreset("ddr-2004");
  MemoryMap m;
  m.add({"all", 0, c.capacity_bytes, 0});
  Router router("router", m);
  Dram dram("dram", c);
  // Same channel and bank, different rows.
  const std::uint64_t row_stride = std::uint64_t{c.row_bytes} * c.channels * c.banks;
  sc_core::sc_time da, db;
  ScriptedInitiator a("a", [&](ScriptedInitiator& i) {
    std::vector<unsigned char> x(64);
    da = i.transact(::tlm::TLM_READ_COMMAND, 0, x).delay;
  });
  ScriptedInitiator b("b", [&](ScriptedInitiator& i) {
    std::vector<unsigned char> x(64);
    db = i.transact(::tlm::TLM_READ_COMMAND, 3 * row_stride, x).delay;
  });
  a.socket.bind(router.target_socket);
  b.socket.bind(router.target_socket);
  router.initiator_socket.bind(dram.target_socket);
  sc_core::sc_start();
  // Whichever the scheduler runs first is served alone: a row miss of two bursts.
  const sc_core::sc_time alone = dram.cyclesToTime(c.t.tRCD + c.t.tCL + 2 * c.burstCycles());
  EXPECT_EQ(std::min(da, db), alone);
  EXPECT_GT(std::max(da, db), alone);
  EXPECT_EQ(dram.timing().totals().row_conflicts, 1u);
}

TEST(MemoryMap, DefaultLayoutHoldsEveryBufferOnPageBoundaries) {
  const MemoryMap m = defaultMemoryMap({});
  ASSERT_EQ(m.regions().size(), 4u);
  EXPECT_EQ(m.find("z")->size, 1280u * 1024 * 4);
  EXPECT_EQ(m.find("stencil")->base, m.find("z")->end());
  EXPECT_GE(m.find("psv")->size, 4u * 160 * 128 * 2);
  EXPECT_EQ(m.find("delay_stream")->size, 1u << 20);
  for (const auto& r : m.regions()) EXPECT_EQ(r.base % kRegionAlignment, 0u) << r.name;
  EXPECT_EQ(m.find(m.end()), nullptr);
  MemoryMap bad;
  bad.add({"x", 0, 100, 0});
  EXPECT_THROW(bad.add({"y", 50, 100, 0}), std::invalid_argument);
  EXPECT_THROW(bad.add({"z", 500, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace hsvsim::mem
