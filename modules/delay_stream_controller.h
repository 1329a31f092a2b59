#pragma once
// What Stage 1 and Stage 2 see of the delay-stream controller (paper Sections 4.3, 4.3.1,
// 5.1), whichever twin runs it: the TLM unit (delay_stream.h) or the RTL
// (rtl/delay_stream_transactor.h). A module on the data path (docs/hardware.md, "Control
// targets"): Stage 1 writes triangles, render states and the end of each volume's
// classification to its `writer` target, Stage 2 asks its `reader` target for a volume's
// next entry; the ring buffer is in memory, reached through the two ports. Both twins
// keep the ring's entries and the reader's policy in RingEntries (ring_entries.h) and
// write the same bytes into the ring (docs/accounting.md, "Counters").

#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

#include "config/timing_mode.h"
#include "golden/delay_stream_encoder.h"
#include "golden/frame.h"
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
  // writer: WRITE of the frame's index (4 bytes): a new frame; the vertex history restarts.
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

// What a controller counts over a frame, for its statistics (the same in both twins).
struct DelayStreamCounts {
  std::uint64_t bytes_written = 0, bytes_read = 0, max_used = 0, full_waits = 0;
};

class RingEntries;

// The kind of entry a writer's register write makes.
RingEntryKind entryKindAt(std::uint64_t address);

// What a writer's entry of `kind` with its register data puts into the ring, appended to
// `out` by the compression's `encoder` (the one piece of arithmetic both twins' rings
// follow); false when nothing goes into the ring's order (a render state that did not
// change). A frame begin restarts the history and goes into the order with no bytes.
// Whether `bytes` (`size` of them) are, bit for bit, the positions Stage 1 wrote for
// triangle `triangle` of `volume` (signed zeros and NaN payloads included: that is what the
// stream keeps). Stage 2 checks every triangle it reads with it; the RTL controller's
// transactor its block's answers, to name the RTL as the one that differs.
bool isSentTriangle(const VolumeWork& volume, std::uint32_t triangle, const std::uint8_t* bytes,
                    std::size_t size);

bool encodeRingEntry(golden::DelayStreamEncoder& encoder, RingEntryKind kind,
                     const std::uint8_t* data, std::vector<std::uint8_t>* out);

class DelayStreamController : public sc_core::sc_module, public mem::StatisticsSource {
 public:
  mem::QueuedTarget writer;  // Stage 1
  mem::QueuedTarget reader;  // Stage 2
  MemoryPort write_port;     // the ring writes
  MemoryPort read_port;      // the ring reads

  // Bytes the ring holds.
  virtual std::uint64_t occupancy() const = 0;
  // The pins and state registers of an RTL twin, into a wave file (testbench/wave_trace.h).
  virtual void traceSignals(sc_core::sc_trace_file* /*file*/, const std::string& /*scope*/) const {}

 protected:
  // Each port keeps up to `outstanding` memory requests in flight.
  DelayStreamController(const sc_core::sc_module_name& name, std::uint32_t outstanding,
                        config::TimingMode mode);

  // A writer's request checked against the register map: OK, or the error it is answered
  // with (set on `p`).
  static bool isWriterRequest(::tlm::tlm_generic_payload& p);
  // A reader's request checked likewise: a READ of kEntry into at least kTriangleBytes.
  static bool isReaderRequest(::tlm::tlm_generic_payload& p);
  static std::vector<mem::Statistic> statisticsOf(std::uint64_t capacity,
                                                  const DelayStreamCounts& counts,
                                                  const RingEntries& entries);
};

}  // namespace hsvsim::modules
