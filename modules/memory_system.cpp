#include "modules/memory_system.h"

namespace hsvsim::modules {
namespace {

// Router outputs of the front router.
enum FrontOutput : unsigned { kDirect = 0, kZCache = 1, kStencilCache = 2, kPsvCache = 3 };

}  // namespace

mem::MemoryMap MemorySystem::frontMap(const FrameLayout& layout) {
  mem::MemoryMap map;
  for (mem::MemoryRegion r : layout.map().regions()) {
    if (r.name == "z") r.target = kZCache;
    if (r.name == "stencil") r.target = kStencilCache;
    if (r.name == "psv") r.target = kPsvCache;
    if (r.name == "delay_stream") r.target = kDirect;
    map.add(r);
  }
  return map;
}

MemorySystem::MemorySystem(const sc_core::sc_module_name& name, const config::MemoryConfig& config,
                           const FrameLayout& layout, config::TimingMode mode, bool protocol_checks,
                           mem::ArmedFault fault)
    : sc_core::sc_module(name),
      binder_(protocol_checks),
      front_("interconnect", frontMap(layout)),
      z_cache_(std::make_unique<mem::Cache>("z_cache", config.caches.z, mode, fault)),
      stencil_cache_(
          std::make_unique<mem::Cache>("stencil_cache", config.caches.stencil, mode, fault)),
      psv_cache_(std::make_unique<mem::Cache>("psv_cache", config.caches.psv, mode, fault)),
      back_("memory_bus", layout.map()),
      dram_("dram", config.dram, mode, fault),
      mode_(mode) {
  // Router outputs in FrontOutput order.
  binder_.bind(front_.initiator_socket, back_.target_socket);
  binder_.bind(front_.initiator_socket, z_cache_->target_socket);
  binder_.bind(front_.initiator_socket, stencil_cache_->target_socket);
  binder_.bind(front_.initiator_socket, psv_cache_->target_socket);
  binder_.bind(z_cache_->initiator_socket, back_.target_socket);
  binder_.bind(stencil_cache_->initiator_socket, back_.target_socket);
  binder_.bind(psv_cache_->initiator_socket, back_.target_socket);
  binder_.bind(back_.initiator_socket, dram_.target_socket);
}

void MemorySystem::flushCaches(sc_core::sc_time& delay) {
  for (mem::Cache* c : {z_cache_.get(), stencil_cache_.get(), psv_cache_.get()}) {
    if (mode_ == config::TimingMode::ApproximatelyTimed) {
      c->flushAndWait();
    } else {
      c->flush(delay);
    }
    c->invalidate();
  }
  if (mode_ == config::TimingMode::LooselyTimed) {
    const sc_core::sc_time& now = sc_core::sc_time_stamp();
    delay = dram_.drainWrites(now + delay) - now;
  }
}

}  // namespace hsvsim::modules
