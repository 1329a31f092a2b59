#pragma once
// The memory side of one pipeline: the units' interconnect (a router decoding the frame's
// memory map), the Z, stencil and PSV caches on their regions, the delay stream straight to
// memory, a second router merging the caches onto the DRAM, and the DRAM.
//
//   units ──► front router ─┬─ z ──────► Z cache ───────┐
//                           ├─ stencil ► stencil cache ──┤
//                           ├─ psv ────► PSV cache ──────┼─► back router ──► DRAM
//                           └─ delay_stream ─────────────┘

#include <memory>

#include <systemc>

#include "config/memory_config.h"
#include "config/timing_mode.h"
#include "modules/frame_layout.h"
#include "modules/socket_binder.h"
#include "tlm/cache.h"
#include "tlm/dram.h"
#include "tlm/router.h"

namespace hsvsim::modules {

class MemorySystem : public sc_core::sc_module {
 public:
  // protocol_checks: the base-protocol checker on every binding (socket_binder.h); fault:
  // the run's armed fault, for the caches and the DRAM (tlm/fault.h).
  MemorySystem(const sc_core::sc_module_name& name, const config::MemoryConfig& config,
               const FrameLayout& layout, config::TimingMode mode, bool protocol_checks = false,
               mem::ArmedFault fault = nullptr);

  // Binds a unit's memory socket to the interconnect.
  template <typename Socket>
  void attach(Socket& socket) {
    binder_.bind(socket, front_.target_socket);
  }
  mem::Router& interconnect() { return front_; }
  mem::Dram& dram() { return dram_; }
  mem::Cache& zCache() { return *z_cache_; }
  mem::Cache& stencilCache() { return *stencil_cache_; }
  mem::Cache& psvCache() { return *psv_cache_; }

  // Writes back every dirty line and drops all lines: the end of a frame. Loosely timed it
  // advances the caller's local offset `delay` until the DRAM has served every write it
  // queued; approximately timed it waits in the caller's thread until memory has every line.
  void flushCaches(sc_core::sc_time& delay);

 private:
  static mem::MemoryMap frontMap(const FrameLayout& layout);

  SocketBinder binder_;
  mem::Router front_;
  std::unique_ptr<mem::Cache> z_cache_, stencil_cache_, psv_cache_;
  mem::Router back_;
  mem::Dram dram_;
  config::TimingMode mode_;
};

}  // namespace hsvsim::modules
