#include "modules/delay_stream_controller.h"

#include <cstring>

#include "modules/ring_entries.h"

namespace hsvsim::modules {

DelayStreamController::DelayStreamController(const sc_core::sc_module_name& name,
                                             std::uint32_t outstanding, config::TimingMode mode)
    : sc_core::sc_module(name),
      writer("writer", mode),
      reader("reader", mode),
      write_port("write_port", outstanding, mode),
      read_port("read_port", outstanding, mode) {}

bool isSentTriangle(const VolumeWork& volume, std::uint32_t triangle, const std::uint8_t* bytes,
                    std::size_t size) {
  const golden::ClipTriangle& sent = volume.source->triangles[triangle];
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  return size == sizeof sent.v && std::memcmp(bytes, sent.v.data(), sizeof sent.v) == 0;
}

RingEntryKind entryKindAt(std::uint64_t address) {
  switch (address) {
    case DelayStreamRegisters::kEntry:
      return RingEntryKind::Triangle;
    case DelayStreamRegisters::kRenderState:
      return RingEntryKind::RenderState;
    default:
      return RingEntryKind::FrameBegin;
  }
}

bool encodeRingEntry(golden::DelayStreamEncoder& encoder, RingEntryKind kind,
                     const std::uint8_t* data, std::vector<std::uint8_t>* out) {
  switch (kind) {
    case RingEntryKind::Triangle: {
      golden::ClipTriangle t;
      std::memcpy(t.v.data(), data, sizeof t.v);
      encoder.encodeTriangle(t, out);
      return true;
    }
    case RingEntryKind::RenderState:
      return encoder.encodeVolumeStart(static_cast<golden::StencilMethod>(data[0]), out) > 0;
    case RingEntryKind::FrameBegin:
      break;
  }
  encoder.reset();
  return true;
}

bool DelayStreamController::isWriterRequest(::tlm::tlm_generic_payload& p) {
  const std::uint64_t address = p.get_address();
  const std::uint32_t expected = address == DelayStreamRegisters::kEntry
                                     ? DelayStreamRegisters::kTriangleBytes
                                     : DelayStreamRegisters::kWordBytes;
  if (!p.get_extension<DelayStreamExtension>()) {
    p.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
  } else if (!p.is_write()) {
    p.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
  } else if (address != DelayStreamRegisters::kEntry &&
             address != DelayStreamRegisters::kClassified &&
             address != DelayStreamRegisters::kRenderState &&
             address != DelayStreamRegisters::kFrameBegin) {
    p.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
  } else if (p.get_data_length() != expected) {
    p.set_response_status(::tlm::TLM_BURST_ERROR_RESPONSE);
  } else {
    p.set_response_status(::tlm::TLM_OK_RESPONSE);
    return true;
  }
  return false;
}

bool DelayStreamController::isReaderRequest(::tlm::tlm_generic_payload& p) {
  if (!p.get_extension<DelayStreamExtension>()) {
    p.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
  } else if (!p.is_read()) {
    p.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
  } else if (p.get_address() != DelayStreamRegisters::kEntry) {
    p.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
  } else if (p.get_data_length() < DelayStreamRegisters::kTriangleBytes) {
    p.set_response_status(::tlm::TLM_BURST_ERROR_RESPONSE);
  } else {
    p.set_response_status(::tlm::TLM_OK_RESPONSE);
    return true;
  }
  return false;
}

std::vector<mem::Statistic> DelayStreamController::statisticsOf(std::uint64_t capacity,
                                                                const DelayStreamCounts& c,
                                                                const RingEntries& entries) {
  return {
      {"capacity", "bytes", "size of the ring buffer", static_cast<double>(capacity),
       mem::StatisticKind::Constant},
      {"bytes_written", "bytes", "bytes written to the ring (compressed triangles, state words)",
       static_cast<double>(c.bytes_written)},
      {"bytes_read", "bytes", "bytes read back from the ring for Stage 2",
       static_cast<double>(c.bytes_read)},
      {"max_occupancy", "bytes", "most bytes held at once", static_cast<double>(c.max_used),
       mem::StatisticKind::Maximum},
      {"full_waits", "count", "entries of Stage 1's that found the ring full and waited",
       static_cast<double>(c.full_waits)},
      {"volumes_classified", "count", "volumes whose classification Stage 1 reported complete",
       static_cast<double>(entries.volumesClassified())},
      {"volumes_started_early", "count",
       "volumes whose entries went to Stage 2 before their classification was complete",
       static_cast<double>(entries.volumesStartedEarly())},
  };
}

}  // namespace hsvsim::modules
