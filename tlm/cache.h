#pragma once
// A set-associative cache between the units and memory: target toward the units,
// initiator toward memory; size, line size and associativity; write-back or
// write-through; write-allocate or not; LRU replacement; flush and invalidate.
// transport_dbg passes through and sees dirty lines; DMI is never granted (it would bypass
// the cache). This is the PSV cache (2 kB by default) and the Z and stencil caches.
//
// Loosely timed (b_transport), a miss fills its line within the call, and a dirty victim's
// write-back holds one of `write_buffer` entries until memory has it; with none free, the
// miss waits for the first to free (back-pressure, as approximately timed). Approximately timed
// (nb_transport, cache_at.cpp): a miss takes one of `mshrs` miss registers and the cache
// goes on (hit under miss); later misses to the same line merge into its register and
// wait for the same fill; a dirty victim goes to a write buffer of `write_buffer` entries.
// A request that finds no free register, no victim that is not being filled, or no free
// write-buffer entry waits for one: its END_REQ is delayed. Writes to a line being filled
// are applied at once and the fill fills around them; a write behind a waiting read of
// the same line waits for the fill, so that the read sees the older data.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include <tlm_utils/peq_with_cb_and_phase.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "config/cache_config.h"
#include "config/timing_mode.h"
#include "tlm/fault.h"
#include "tlm/memory_coverage.h"
#include "tlm/payload_pool.h"
#include "tlm/request_sender.h"
#include "tlm/response_sender.h"
#include "tlm/statistics.h"
#include "tlm/traffic_class.h"
#include "tlm/traffic_statistics.h"

namespace hsvsim::mem {

// The cache's deliberate bug (tlm/fault.h).
inline constexpr FaultInfo kCacheDropsWriteBack{
    "cache-drops-writeback", 4,
    "a cache discards a dirty line (eviction or end-of-frame flush) instead of writing it back"};

struct CacheStats {
  std::uint64_t read_hits = 0, read_misses = 0, write_hits = 0, write_misses = 0;
  std::uint64_t fills = 0, writebacks = 0;
  TrafficBytes bytes_read{}, bytes_written{};                     // upstream
  std::uint64_t memory_bytes_read = 0, memory_bytes_written = 0;  // downstream
  // Approximately timed only: misses merged into a fill already on its way (counted as
  // misses too), and requests whose END_REQ waited for a register, a victim or a
  // write-buffer entry.
  std::uint64_t merged_misses = 0, requests_delayed = 0;

  CacheStats& operator+=(const CacheStats& o);
};

class Cache : public sc_core::sc_module, public StatisticsSource {
 public:
  tlm_utils::simple_target_socket<Cache> target_socket;
  tlm_utils::simple_initiator_socket<Cache> initiator_socket;

  // `fault`: the armed fault of the run (tlm/fault.h); the cache's is kCacheDropsWriteBack (above).
  Cache(const sc_core::sc_module_name& name, const config::CacheConfig& config,
        config::TimingMode mode = config::TimingMode::LooselyTimed, ArmedFault fault = nullptr);
  Cache(const Cache&) = delete;
  Cache& operator=(const Cache&) = delete;

  // Writes every dirty line back, advancing the caller's local time offset (loosely timed).
  void flush(sc_core::sc_time& delay);
  // Writes every dirty line back and returns when memory has them (approximately timed;
  // from a thread).
  void flushAndWait();
  // Drops every line, dirty or not: for buffers whose contents are dead.
  void invalidate();

  const config::CacheConfig& config() const { return config_; }
  // The frame's counts (tlm/statistics.h) and the run's so far.
  const CacheStats& stats() const { return stats_; }
  CacheStats runStats() const;
  sc_core::sc_time cyclesToTime(std::uint64_t cycles) const;
  std::vector<Statistic> statistics() const override;
  void closeFrame() override;

 private:
  struct Line {
    bool valid = false, dirty = false;
    bool filling = false;  // its fill is on its way (valid is false until it arrives)
    std::uint64_t tag = 0, last_use = 0;
    TrafficClass traffic = TrafficClass::Other;  // of the data it holds
  };
  // An upstream request being served (approximately timed).
  struct Access {
    ::tlm::tlm_generic_payload* payload = nullptr;
    std::uint64_t address = 0;  // of the next line part to take
    unsigned char* data = nullptr;
    std::uint32_t remaining = 0;      // bytes not yet taken
    std::uint32_t waiting_fills = 0;  // line parts waiting for a fill
    sc_core::sc_time ready;           // when its taken parts are done
  };
  struct Waiter {
    std::size_t access;  // index into accesses_
    std::uint32_t offset, length;
    unsigned char* data;
  };
  struct Mshr {
    bool busy = false;
    std::size_t line = 0;
    std::vector<unsigned char> fill;
    std::vector<std::uint8_t> written;  // per byte: written while the fill was on its way
    std::vector<Waiter> readers;        // in arrival order
  };
  struct WriteBufferEntry {
    bool busy = false;
    std::vector<unsigned char> data;
  };

  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  unsigned int transport_dbg(::tlm::tlm_generic_payload& payload);
  bool get_direct_mem_ptr(::tlm::tlm_generic_payload&, ::tlm::tlm_dmi&) { return false; }

  // One access within a single line; false when memory refused a transfer.
  bool accessLine(std::uint64_t address, unsigned char* data, std::uint32_t length, bool write,
                  TrafficClass traffic, sc_core::sc_time& delay,
                  ::tlm::tlm_response_status& status);
  // Loosely timed: moves `delay` on to when a write-buffer entry is free, and takes it.
  void takeWriteBufferEntry(sc_core::sc_time& delay);
  bool memoryTransfer(bool write, std::uint64_t address, unsigned char* data, std::uint32_t length,
                      TrafficClass traffic, sc_core::sc_time& delay,
                      ::tlm::tlm_response_status& status);
  std::size_t lineIndex(std::size_t set, std::size_t way) const { return set * config_.ways + way; }
  // The way of `set` holding `tag` (valid or filling), or lines_.size().
  std::size_t findLine(std::size_t set, std::uint64_t tag) const;
  // An invalid way of `set`, else its least recently used line not being filled; or
  // lines_.size() when every way is being filled.
  std::size_t victimLine(std::size_t set) const;
  // Line numbers and the (set, tag) that hold them, both ways.
  std::size_t setOf(std::uint64_t line_number) const {
    const std::uint64_t hash = config_.xor_sets ? line_number >> set_shift_ : 0;
    return static_cast<std::size_t>((line_number ^ hash) & (sets_ - 1));
  }
  std::uint64_t tagOf(std::uint64_t line_number) const { return line_number >> set_shift_; }
  std::uint64_t lineNumberOf(std::size_t set, std::uint64_t tag) const {
    const std::uint64_t hash = config_.xor_sets ? tag & (sets_ - 1) : 0;
    return tag << set_shift_ | (set ^ hash);
  }
  std::uint64_t lineBase(std::size_t index) const {
    return lineNumberOf(index / config_.ways, lines_[index].tag) << line_shift_;
  }

  // Approximately timed (cache_at.cpp).
  ::tlm::tlm_sync_enum nb_transport_fw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay);
  ::tlm::tlm_sync_enum nb_transport_bw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay);
  // Takes the access's line parts in order; false when one has to wait for resources.
  bool takeParts(std::size_t access);
  bool takePart(std::size_t access, std::uint64_t address, unsigned char* data,
                std::uint32_t length);
  // One line's part of an access, as takePart's steps see it.
  struct Part {
    std::size_t access;
    std::uint64_t address;
    unsigned char* data;
    std::uint32_t length, offset;  // offset: of the part in its line
    bool write;
    TrafficClass traffic;
    sc_core::sc_time now;  // when the access reached the cache, or now if later
  };
  // takePart's steps, by where the line is: being filled (the part merges into its miss
  // register), present (a hit), absent for a write that does not allocate (around the
  // cache), or absent (a miss that allocates). Each is false when it must wait.
  bool takePartOfFillingLine(const Part& part, std::size_t line);
  bool takePartOfHit(const Part& part, std::size_t line);
  bool takePartAround(const Part& part);
  bool takePartOfMiss(const Part& part, std::size_t set, std::uint64_t tag);
  // Sends a write of `length` bytes from `data` through the write buffer, if it has room.
  bool bufferWrite(std::uint64_t address, const unsigned char* data, std::uint32_t length,
                   TrafficClass traffic);
  void startFill(std::size_t line, TrafficClass traffic);
  void fillArrived(::tlm::tlm_generic_payload& fill);
  void memoryResponded(::tlm::tlm_generic_payload& payload);
  void handleMemoryResponses();
  void handleMemoryResponse(::tlm::tlm_generic_payload& payload);
  // Responds once every part of the access is done.
  void finishIfDone(std::size_t access);
  void respond(::tlm::tlm_generic_payload& payload, const ::tlm::tlm_phase& phase);
  // Retries the request whose END_REQ waits, after resources were freed.
  void retryWaiting();
  bool anyInFlight() const;
  Mshr& mshrFilling(std::size_t line);
  unsigned char* lineData(std::size_t index) { return &data_[index * config_.line_bytes]; }
  // Counts the event in the statistics and in the functional coverage.
  void record(CacheEvent event);

  config::CacheConfig config_;
  std::uint32_t sets_;
  std::vector<Line> lines_;
  std::vector<unsigned char> data_;
  std::uint64_t use_clock_ = 0;
  sc_core::sc_time hit_time_;                     // hit_cycles, converted once
  std::uint32_t line_shift_ = 0, set_shift_ = 0;  // log2 of line_bytes and of sets_
  PayloadPool pool_;
  CacheStats stats_;    // this frame
  CacheStats earlier_;  // the frames before it
  FaultTrigger dropped_writeback_;
  Coverpoint& coverage_;
  std::size_t coverage_row_;
  TrafficExtension* serving_ = nullptr;  // of the request being served, for its trace
  // Loosely timed only: when the write-backs holding write-buffer entries end, earliest first.
  std::priority_queue<sc_core::sc_time, std::vector<sc_core::sc_time>, std::greater<>>
      write_backs_ending_;
  // Approximately timed only.
  std::vector<Access> accesses_;
  std::vector<std::size_t> free_accesses_;
  std::vector<Mshr> mshrs_;
  std::vector<WriteBufferEntry> write_buffer_;
  std::optional<std::size_t> waiting_;  // the access whose END_REQ waits
  bool retrying_ = false;
  std::unique_ptr<RequestSender> memory_requests_;
  tlm_utils::peq_with_cb_and_phase<Cache> done_;
  ResponseSender responses_;
  sc_core::sc_event freed_;  // a register or write-buffer entry became free
  std::vector<::tlm::tlm_generic_payload*> arrived_;  // memory's responses, to handle
  sc_core::sc_event arrival_;
};

}  // namespace hsvsim::mem
