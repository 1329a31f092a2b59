// Transactions per second through the TLM memory system, single-threaded, loosely timed
// with temporal decoupling (the initiator keeps a local time offset and never waits):
// router + cache + DRAM, and the DRAM alone. Run: build/bench/tlm_bench
//
// SystemC allows one elaboration per process: sc_main builds both paths once, completes
// elaboration, and the benchmarks call the sockets from sc_main (LT targets never wait).

#include <benchmark/benchmark.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "tlm/cache.h"
#include "tlm/dram.h"
#include "tlm/payload_pool.h"
#include "tlm/payload_setup.h"
#include "tlm/router.h"

namespace {

using namespace hsvsim::mem;

struct Initiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<Initiator> socket;
  explicit Initiator(const sc_core::sc_module_name& n) : sc_core::sc_module(n), socket("socket") {}
};

struct System {
  System()
      : router("router",
               [] {
                 MemoryMap m;
                 m.add({"all", 0, hsvsim::config::dramPreset("ddr-2004")->capacity_bytes, 0});
                 return m;
               }()),
        cache("cache", hsvsim::config::CacheConfig{}),
        dram_behind_cache("dram_behind_cache", *hsvsim::config::dramPreset("ddr-2004")),
        dram_alone("dram_alone", *hsvsim::config::dramPreset("ddr-2004")),
        to_router("to_router"),
        to_dram("to_dram") {
    to_router.socket.bind(router.target_socket);
    router.initiator_socket.bind(cache.target_socket);
    cache.initiator_socket.bind(dram_behind_cache.target_socket);
    to_dram.socket.bind(dram_alone.target_socket);
  }
  Router router;
  Cache cache;
  Dram dram_behind_cache, dram_alone;
  Initiator to_router, to_dram;
};

System* g_system = nullptr;

// Sequential reads of `bytes`, recycling one pooled payload.
void run(benchmark::State& state, Initiator& initiator, unsigned bytes) {
  PayloadPool pool;
  unsigned char data[64];
  sc_core::sc_time local = sc_core::SC_ZERO_TIME;
  std::uint64_t address = 0;
  for (auto _ : state) {
    ::tlm::tlm_generic_payload* p = pool.acquire(TrafficClass::Psv);
    setUpAccess(*p, false, address, data, bytes);
    initiator.socket->b_transport(*p, local);
    benchmark::DoNotOptimize(p->get_response_status());
    p->release();
    address = (address + bytes) % (64u << 20);
  }
  state.counters["transactions_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["payloads_allocated"] = static_cast<double>(pool.allocated());
}

void BM_RouterCacheDram(benchmark::State& state) {
  run(state, g_system->to_router, static_cast<unsigned>(state.range(0)));
}
void BM_DramAlone(benchmark::State& state) {
  run(state, g_system->to_dram, static_cast<unsigned>(state.range(0)));
}

BENCHMARK(BM_RouterCacheDram)->Arg(8)->Arg(64);
BENCHMARK(BM_DramAlone)->Arg(32)->Arg(64);

}  // namespace

int sc_main(int argc, char** argv) {
  System system;
  g_system = &system;
  sc_core::sc_start(sc_core::SC_ZERO_TIME);  // completes elaboration and binding
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
