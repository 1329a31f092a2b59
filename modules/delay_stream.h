#pragma once
// The delay-stream controller (paper Sections 4.3, 4.3.1, 5.1): a ring buffer in memory
// that Stage 1 writes and Stage 2 reads, holding each volume's triangles with history-based
// vertex compression (positions only) and its render-state changes; BSV / ESV markers
// bypass it. It is a module on the data path (docs/hardware.md, "Control targets"): Stage 1
// writes triangles, render states and the end of each volume's classification to its
// `writer` target, Stage 2 asks its `reader` target for a volume's next entry; its two
// processes compress into and decompress out of the ring, which they own in memory through
// their ports. A writer that finds the ring full waits (its request is not
// answered): the ring is full, and the reader is then given a volume's entries before its
// classification is complete (Section 4.3.1).

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include <systemc>
#include <tlm>

#include "golden/delay_stream_decoder.h"
#include "golden/delay_stream_encoder.h"
#include "modules/frame_layout.h"
#include "modules/memory_port.h"
#include "modules/pipeline_tokens.h"
#include "tlm/fault.h"
#include "tlm/queued_target.h"
#include "tlm/statistics.h"

namespace hsvsim::modules {

// The delay stream's deliberate bugs (tlm/fault.h).
inline constexpr mem::FaultInfo kDelayStreamDropsTriangle{
    "delay-stream-drops-triangle", 8,
    "the delay stream reads a triangle from the ring but never hands it to Stage 2"};
inline constexpr mem::FaultInfo kDelayStreamDuplicatesTriangle{
    "delay-stream-duplicates-triangle", 8, "the delay stream hands a triangle to Stage 2 twice"};

enum class RingEntryKind : std::uint8_t {
  Triangle,
  RenderState,  // the stencil method changed
  FrameBegin,   // the vertex history restarts (no bytes in the ring)
};

// An entry of the ring: its bytes are in memory, this is what the controller keeps beside
// them.
struct RingEntry {
  RingEntryKind kind = RingEntryKind::Triangle;
  const VolumeWork* volume = nullptr;  // set by the controller from the writer's request
  std::uint32_t triangle = 0;          // the input triangle's index in its volume
  std::vector<PairVisit> visits;       // the pairs Stage 1 classified, for Stage 2
  std::uint32_t bytes = 0;             // encoded bytes in the ring
};

// The controller's register map.
struct DelayStreamRegisters {
  // writer: WRITE of a triangle's clip-space positions (3 x x, y, z, w as float32, 48
  // bytes), compressed into the ring. reader: READ into a buffer of 48 bytes, the next
  // entry decompressed (a triangle's positions, or a render-state word's 4 bytes).
  static constexpr std::uint64_t kEntry = 0x0;
  // writer: WRITE of the volume's id (4 bytes): its classification is complete.
  static constexpr std::uint64_t kClassified = 0x4;
  // writer: WRITE of the volume's stencil method (4 bytes, in the low byte) at its BSV; it
  // goes into the ring when it differs from the last.
  static constexpr std::uint64_t kRenderState = 0x8;
  // writer: WRITE (4 bytes, ignored): a new frame; the vertex history restarts.
  static constexpr std::uint64_t kFrameBegin = 0xC;
  static constexpr std::uint32_t kTriangleBytes = sizeof(golden::ClipTriangle::v);
  static constexpr std::uint32_t kWordBytes = 4;
};

// What a delay-stream transaction carries beside its data.
struct DelayStreamExtension : ::tlm::tlm_extension<DelayStreamExtension> {
  const VolumeWork* volume = nullptr;  // the volume the transaction is about
  RingEntry entry;           // kEntry write: its side data, taken by the controller; read: returned
  bool classified = false;   // read: the volume's classification was complete
  bool volume_end = false;   // read: the volume has no more entries
  std::uint32_t length = 0;  // write: bytes that went into the ring; read: bytes in the data

  ::tlm::tlm_extension_base* clone() const override { return new DelayStreamExtension(*this); }
  void copy_from(const ::tlm::tlm_extension_base& other) override {
    *this = static_cast<const DelayStreamExtension&>(other);
  }
};

class DelayStream : public sc_core::sc_module, public mem::StatisticsSource {
 public:
  mem::QueuedTarget writer;  // Stage 1
  mem::QueuedTarget reader;  // Stage 2
  MemoryPort write_port;     // the ring writes, of the writer's process
  MemoryPort read_port;      // the ring reads, of the reader's process

  // Each of the two ports keeps up to `outstanding` memory requests in flight. `fault`: the
  // run's armed fault (tlm/fault.h); the controller's are kDelayStreamDropsTriangle and
  // kDelayStreamDuplicatesTriangle (above). `history_entries`: the compression's vertex history.
  DelayStream(const sc_core::sc_module_name& name, const FrameLayout& layout,
              std::uint32_t outstanding, config::TimingMode mode, mem::ArmedFault fault = nullptr,
              std::uint32_t history_entries = golden::VertexHistory::kDefaultEntries);

  std::uint64_t occupancy() const { return used_; }
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  void writeProcess();
  void readProcess();
  // The writer's requests; each sets the response status.
  void serveWrite(::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  // Compresses a triangle or render state into `encoded_`, or queues a frame marker.
  bool encode(::tlm::tlm_generic_payload& p, RingEntry& entry);
  // Appends `encoded_` as the entry, once it fits; returns the writer's annotation.
  sc_core::sc_time append(RingEntry entry);
  void markClassified(const VolumeWork* volume);
  // Decompresses the entry's ring bytes (`ring_bytes_`) into the reader's data.
  bool decode(const RingEntry& entry, ::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  // The reader's request, once it can be answered: true when answered.
  bool answerRead(::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  // Answers the reader with the triangle the duplicating fault kept, once more.
  void answerDuplicate(::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  bool isClassified(const VolumeWork* volume) const;
  bool fits(std::uint64_t bytes) const { return used_ + bytes <= capacity_; }
  // Splits [offset, offset + n) of the ring at its end into at most two accesses.
  template <typename Fn>
  void forEachPiece(std::uint64_t offset, std::uint64_t n, Fn&& fn) const;

  std::uint64_t base_, capacity_;
  golden::DelayStreamEncoder encoder_;
  golden::DelayStreamDecoder decoder_;
  std::vector<std::uint8_t> encoded_, ring_bytes_;
  std::uint64_t head_ = 0, used_ = 0;  // ring offsets of the oldest byte, bytes held
  std::deque<RingEntry> entries_;
  std::vector<const VolumeWork*> classified_;  // classified, their end not yet read
  const VolumeWork* started_early_ = nullptr;  // read before its classification completed
  bool writer_waiting_ = false;
  sc_core::sc_event changed_, space_freed_;
  std::uint64_t bytes_written_ = 0, bytes_read_ = 0, max_used_ = 0, full_waits_ = 0;
  std::uint64_t volumes_classified_ = 0, volumes_started_early_ = 0;
  mem::FaultTrigger dropped_, duplicated_;
  struct Duplicate {
    RingEntry entry;
    golden::ClipTriangle triangle;
  };
  std::optional<Duplicate> duplicate_;  // a triangle to hand to the reader again
};

}  // namespace hsvsim::modules
