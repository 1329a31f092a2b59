#pragma once
// The delay-stream controller as a TLM unit (paper Sections 4.3, 4.3.1, 5.1): a ring buffer
// in memory that Stage 1 writes and Stage 2 reads, holding each volume's triangles with
// history-based vertex compression (positions only) and its render-state changes; BSV /
// ESV markers bypass it. Its targets and register map are delay_stream_controller.h's; its
// two processes compress into and decompress out of the ring, which they own in memory
// through their ports. A writer that finds the ring full waits (its request is not
// answered): the ring is full, and the reader is then given a volume's entries before its
// classification is complete (Section 4.3.1). Its RTL twin is rtl/delay_stream.sv.

#include <cstdint>
#include <optional>
#include <vector>

#include <systemc>
#include <tlm>

#include "golden/delay_stream_decoder.h"
#include "golden/delay_stream_encoder.h"
#include "modules/delay_stream_controller.h"
#include "modules/frame_layout.h"
#include "modules/ring_entries.h"

namespace hsvsim::modules {

class DelayStream : public DelayStreamController {
 public:
  // Each of the two ports keeps up to `outstanding` memory requests in flight. `fault`: the
  // run's armed fault (tlm/fault.h); the controller's are kDelayStreamDropsTriangle and
  // kDelayStreamDuplicatesTriangle. `history_entries`: the compression's vertex history.
  DelayStream(const sc_core::sc_module_name& name, const FrameLayout& layout,
              std::uint32_t outstanding, config::TimingMode mode, mem::ArmedFault fault = nullptr,
              std::uint32_t history_entries = golden::VertexHistory::kDefaultEntries);

  std::uint64_t occupancy() const override { return used_; }
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  void writeProcess();
  void readProcess();
  // A writer's request with the register map checked; sets the response status.
  void serveWrite(::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  // Compresses a triangle or render state into `encoded_`, or queues a frame marker (a frame
  // begin: no bytes, but in the ring's order, so that the reader restarts its history where
  // the writer did).
  bool encode(::tlm::tlm_generic_payload& p, RingEntry& entry);
  // Appends `encoded_` as the entry, once it fits; returns the writer's annotation.
  sc_core::sc_time append(RingEntry entry);
  // Decompresses the entry's ring bytes (`ring_bytes_`) into the reader's data.
  bool decode(const RingEntry& entry, ::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  // The reader's request, once it can be answered: true when answered.
  bool answerRead(::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  // Answers the reader with the triangle the duplicating fault kept, once more.
  void answerDuplicate(::tlm::tlm_generic_payload& p, DelayStreamExtension& x);
  bool fits(std::uint64_t bytes) const { return used_ + bytes <= capacity_; }
  // Splits [offset, offset + n) of the ring at its end into at most two accesses.
  template <typename Fn>
  void forEachPiece(std::uint64_t offset, std::uint64_t n, Fn&& fn) const;

  std::uint64_t base_, capacity_;
  golden::DelayStreamEncoder encoder_;
  golden::DelayStreamDecoder decoder_;
  std::vector<std::uint8_t> encoded_, ring_bytes_;
  std::uint64_t head_ = 0, used_ = 0;  // ring offsets of the oldest byte, bytes held
  RingEntries entries_;
  bool writer_waiting_ = false;
  sc_core::sc_event changed_, space_freed_;
  DelayStreamCounts counts_;
  mem::FaultTrigger dropped_, duplicated_;
  struct Duplicate {
    RingEntry entry;
    golden::ClipTriangle triangle;
  };
  std::optional<Duplicate> duplicate_;  // a triangle to hand to the reader again
};

}  // namespace hsvsim::modules
