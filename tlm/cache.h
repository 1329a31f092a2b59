#pragma once
// A set-associative cache between the units and memory: target toward the units,
// initiator toward memory; size, line size and associativity; write-back or
// write-through; write-allocate or not; LRU replacement; flush and invalidate.
// transport_dbg passes through and sees dirty lines; DMI is never granted (it would bypass
// the cache). This is the PSV cache (2 kB by default) and the Z and stencil caches.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "tlm/payload_pool.h"
#include "tlm/statistics.h"
#include "tlm/traffic_class.h"
#include "tlm/traffic_statistics.h"

namespace hsvsim::mem {

struct CacheConfig {
  std::uint32_t size_bytes = 2048;
  std::uint32_t line_bytes = 64;
  std::uint32_t ways = 4;  // 1: direct-mapped
  std::uint32_t hit_cycles = 1;
  double clock_mhz = 365.0;
  bool write_back = true;  // false: write-through
  bool write_allocate = true;
};

// The largest cache modelled: its data array is allocated whole (docs/limits.md).
inline constexpr std::uint32_t kMaxCacheBytes = 64u << 20;

// The rule between a cache's fields, its size a power-of-two number of sets (each field's
// own range is the parameter table's); the problem names its key under `prefix`.
std::vector<std::string> validate(const CacheConfig& config, const std::string& prefix);

struct CacheStats {
  std::uint64_t read_hits = 0, read_misses = 0, write_hits = 0, write_misses = 0;
  std::uint64_t fills = 0, writebacks = 0;
  TrafficBytes bytes_read{}, bytes_written{};  // upstream
  std::uint64_t memory_bytes_read = 0, memory_bytes_written = 0;                // downstream
};

class Cache : public sc_core::sc_module, public StatisticsSource {
 public:
  tlm_utils::simple_target_socket<Cache> target_socket;
  tlm_utils::simple_initiator_socket<Cache> initiator_socket;

  Cache(const sc_core::sc_module_name& name, const CacheConfig& config);
  Cache(const Cache&) = delete;
  Cache& operator=(const Cache&) = delete;

  // Writes every dirty line back, advancing the caller's local time offset.
  void flush(sc_core::sc_time& delay);
  // Drops every line, dirty or not: for buffers whose contents are dead.
  void invalidate();

  const CacheConfig& config() const { return config_; }
  const CacheStats& stats() const { return stats_; }
  sc_core::sc_time cyclesToTime(std::uint64_t cycles) const;
  std::vector<Statistic> statistics() const override;

 private:
  struct Line {
    bool valid = false, dirty = false;
    std::uint64_t tag = 0, last_use = 0;
    TrafficClass traffic = TrafficClass::Other;  // of the data it holds
  };

  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  unsigned int transport_dbg(::tlm::tlm_generic_payload& payload);
  bool get_direct_mem_ptr(::tlm::tlm_generic_payload&, ::tlm::tlm_dmi&) { return false; }

  // One access within a single line; false when memory refused a transfer.
  bool accessLine(std::uint64_t address, unsigned char* data, std::uint32_t length, bool write,
                  TrafficClass traffic, sc_core::sc_time& delay,
                  ::tlm::tlm_response_status& status);
  bool memoryTransfer(bool write, std::uint64_t address, unsigned char* data, std::uint32_t length,
                      TrafficClass traffic, sc_core::sc_time& delay,
                      ::tlm::tlm_response_status& status);
  std::size_t lineIndex(std::size_t set, std::size_t way) const { return set * config_.ways + way; }
  unsigned char* lineData(std::size_t index) { return &data_[index * config_.line_bytes]; }

  CacheConfig config_;
  std::uint32_t sets_;
  std::vector<Line> lines_;
  std::vector<unsigned char> data_;
  std::uint64_t use_clock_ = 0;
  sc_core::sc_time hit_time_;                     // hit_cycles, converted once
  std::uint32_t line_shift_ = 0, set_shift_ = 0;  // log2 of line_bytes and of sets_
  PayloadPool pool_;
  CacheStats stats_;
};

}  // namespace hsvsim::mem
