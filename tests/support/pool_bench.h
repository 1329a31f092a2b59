#pragma once
// A scripted Stage 1 and Stage 2 on a PSV pool's lock and release registers, for both
// twins' tests (tests/modules/psv_pool_test.cpp, tests/rtl/psv_pool_transactor_test.cpp):
// Stage 1 locks five buffers in a row; Stage 2 releases buffer 1 at 1 us, then 2 and 0 at
// 2 us. With three buffers the fourth and fifth locks wait for those releases.

#include <cstdint>
#include <vector>

#include <systemc>

#include "modules/control_port.h"
#include "modules/psv_buffer_pool.h"

namespace hsvsim::test {

class PoolBench : public sc_core::sc_module {
 public:
  std::vector<std::uint32_t> locked;
  std::vector<sc_core::sc_time> locked_at;
  bool done = false;

  PoolBench(const sc_core::sc_module_name& name, modules::PsvBufferPool& pool,
            config::TimingMode mode)
      : sc_core::sc_module(name),
        lock_port_("lock_port", mode),
        release_port_("release_port", mode) {
    lock_port_.socket.bind(pool.lock.socket);
    release_port_.socket.bind(pool.release.socket);
    SC_HAS_PROCESS(PoolBench);
    SC_THREAD(stage1);
    SC_THREAD(stage2);
  }

 private:
  void lockOne() {
    std::uint32_t b = 99;
    wait(lock_port_.transport({false, modules::PsvBufferPool::kLockRegister, &b, sizeof b}));
    locked.push_back(b);
    locked_at.push_back(sc_core::sc_time_stamp());
  }
  void releaseAt(std::uint32_t buffer, double us) {
    wait(sc_core::sc_time(us, sc_core::SC_US) - sc_core::sc_time_stamp());
    wait(release_port_.transport(
        {true, modules::PsvBufferPool::kReleaseRegister, &buffer, sizeof buffer}));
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

  modules::ControlPort lock_port_, release_port_;
};

}  // namespace hsvsim::test
