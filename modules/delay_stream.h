#pragma once
// The delay-stream controller (paper Sections 4.3, 4.3.1, 5.1): a ring buffer in memory
// that Stage 1 writes and Stage 2 reads, holding each volume's triangles with history-based
// vertex compression (positions only) and its render-state changes. BSV / ESV markers
// bypass it. When a writer waits for space, the ring is full: Stage 2 sees this and starts
// on a volume before its classification is complete.

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include <systemc>

#include "modules/frame_layout.h"
#include "modules/memory_port.h"
#include "modules/pipeline_tokens.h"
#include "tlm/statistics.h"

namespace hsvsim::hw {

struct RingEntry {
  std::shared_ptr<VolumeWork> volume;
  bool state_change = false;  // a render-state word, not a triangle
  std::uint32_t triangle = 0;
  std::vector<PairVisit> visits;
  std::uint32_t bytes = 0;
};

class DelayStream : public sc_core::sc_module, public mem::StatisticsSource {
 public:
  MemoryPort write_port;  // used in Stage 1's thread
  MemoryPort read_port;   // used in Stage 2's thread

  // Each of the two ports keeps up to `outstanding` memory requests in flight.
  DelayStream(const sc_core::sc_module_name& name, const FrameLayout& layout,
              std::uint32_t outstanding, mem::TimingMode mode);

  std::uint64_t capacity() const { return capacity_; }
  bool fits(std::uint64_t bytes) const { return used_ + bytes <= capacity_; }
  // Set by the writer while it waits for space.
  void setWriterWaiting(bool waiting);
  bool writerWaiting() const { return writer_waiting_; }

  // Appends an entry whose encoded bytes fit; returns the writer's local time after the
  // ring writes were issued at `now`.
  sc_core::sc_time push(RingEntry entry, const std::vector<std::uint8_t>& bytes,
                        const sc_core::sc_time& now);
  bool empty() const { return entries_.empty(); }
  const RingEntry& front() const { return entries_.front(); }
  // Reads the oldest entry's bytes back into `bytes` and frees its space.
  sc_core::sc_time pop(RingEntry& entry, std::vector<std::uint8_t>& bytes,
                       const sc_core::sc_time& now);

  // Stage 1 has finished classifying a volume: wakes a Stage 2 waiting for it.
  void notifyClassified() { changed_.notify(sc_core::SC_ZERO_TIME); }
  // Notified when an entry is pushed, space is freed, the writer starts waiting or a
  // volume's classification completes.
  const sc_core::sc_event& changed() const { return changed_; }

  std::uint64_t occupancy() const { return used_; }
  std::vector<mem::Statistic> statistics() const override;

 private:
  // Splits [offset, offset + n) of the ring at its end into at most two accesses.
  template <typename Fn>
  void forEachPiece(std::uint64_t offset, std::uint64_t n, Fn&& fn) const;

  std::uint64_t base_, capacity_;
  std::uint64_t head_ = 0, used_ = 0;  // ring offsets of the oldest byte, bytes held
  std::deque<RingEntry> entries_;
  bool writer_waiting_ = false;
  sc_core::sc_event changed_;
  std::uint64_t bytes_written_ = 0, bytes_read_ = 0, max_used_ = 0, full_waits_ = 0;
};

}  // namespace hsvsim::hw
