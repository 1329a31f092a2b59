#include "modules/delay_stream.h"

#include <algorithm>
#include <cstring>

#include "modules/unit_coverage.h"

namespace hsvsim::modules {

DelayStream::DelayStream(const sc_core::sc_module_name& name, const FrameLayout& layout,
                         std::uint32_t outstanding, config::TimingMode mode, mem::ArmedFault fault,
                         std::uint32_t history_entries)
    : sc_core::sc_module(name),
      writer("writer", mode),
      reader("reader", mode),
      write_port("write_port", outstanding, mode),
      read_port("read_port", outstanding, mode),
      base_(layout.ringBase()),
      capacity_(layout.ringBytes()),
      encoder_(history_entries),
      decoder_(history_entries),
      changed_("changed"),
      space_freed_("space_freed"),
      dropped_(fault, kDelayStreamDropsTriangle),
      duplicated_(fault, kDelayStreamDuplicatesTriangle) {
  SC_HAS_PROCESS(DelayStream);
  SC_THREAD(writeProcess);
  SC_THREAD(readProcess);
}

template <typename Fn>
void DelayStream::forEachPiece(std::uint64_t offset, std::uint64_t n, Fn&& fn) const {
  std::uint64_t done = 0;
  while (done < n) {
    const std::uint64_t at = (offset + done) % capacity_;
    const std::uint64_t len = std::min(n - done, capacity_ - at);
    fn(base_ + at, done, static_cast<std::uint32_t>(len));
    done += len;
  }
}

void DelayStream::writeProcess() {
  for (;;) {
    while (writer.empty()) wait(writer.arrived());
    ::tlm::tlm_generic_payload& p = writer.front();
    auto* x = p.get_extension<DelayStreamExtension>();
    if (!x) {
      p.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
    } else if (!p.is_write()) {
      p.set_response_status(::tlm::TLM_COMMAND_ERROR_RESPONSE);
    } else {
      serveWrite(p, *x);
      continue;
    }
    writer.respond();
  }
}

void DelayStream::serveWrite(::tlm::tlm_generic_payload& p, DelayStreamExtension& x) {
  const std::uint64_t address = p.get_address();
  const std::uint32_t expected = address == DelayStreamRegisters::kEntry
                                     ? DelayStreamRegisters::kTriangleBytes
                                     : DelayStreamRegisters::kWordBytes;
  if (address != DelayStreamRegisters::kEntry && address != DelayStreamRegisters::kClassified &&
      address != DelayStreamRegisters::kRenderState &&
      address != DelayStreamRegisters::kFrameBegin) {
    p.set_response_status(::tlm::TLM_ADDRESS_ERROR_RESPONSE);
    writer.respond();
    return;
  }
  if (p.get_data_length() != expected) {
    p.set_response_status(::tlm::TLM_BURST_ERROR_RESPONSE);
    writer.respond();
    return;
  }
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
  if (address == DelayStreamRegisters::kClassified) {
    markClassified(x.volume);
    writer.respond();
    return;
  }
  RingEntry entry = std::move(x.entry);
  entry.volume = x.volume;
  if (!encode(p, entry)) {
    x.length = 0;
    writer.respond();
    return;
  }
  x.length = static_cast<std::uint32_t>(encoded_.size());
  writer.respond(append(std::move(entry)));
}

bool DelayStream::encode(::tlm::tlm_generic_payload& p, RingEntry& entry) {
  encoded_.clear();
  switch (p.get_address()) {
    case DelayStreamRegisters::kEntry: {
      golden::ClipTriangle t;
      std::memcpy(t.v.data(), p.get_data_ptr(), sizeof t.v);
      entry.kind = RingEntryKind::Triangle;
      encoder_.encodeTriangle(t, &encoded_);
      return true;
    }
    case DelayStreamRegisters::kRenderState:
      entry.kind = RingEntryKind::RenderState;
      return encoder_.encodeVolumeStart(static_cast<golden::StencilMethod>(p.get_data_ptr()[0]),
                                        &encoded_) > 0;
    default:
      // A frame marker: no bytes, but in the ring's order, so that the reader restarts its
      // history where the writer did.
      encoder_.reset();
      entry.kind = RingEntryKind::FrameBegin;
      return true;
  }
}

void DelayStream::markClassified(const VolumeWork* volume) {
  classified_.push_back(volume);
  ++volumes_classified_;
  changed_.notify(sc_core::SC_ZERO_TIME);
}

sc_core::sc_time DelayStream::append(RingEntry entry) {
  const auto n = static_cast<std::uint32_t>(encoded_.size());
  if (!fits(n)) {
    // The ring is full: the reader may now start on a volume that is not yet classified.
    ++full_waits_;
    unitCoverage().delay_stream.sample(0);
    writer_waiting_ = true;
    changed_.notify(sc_core::SC_ZERO_TIME);
    while (!fits(n)) wait(space_freed_);
    writer_waiting_ = false;
  }
  // Posted writes: the writer goes on once they are issued.
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  forEachPiece(head_ + used_, n, [&](std::uint64_t address, std::uint64_t from, std::uint32_t len) {
    t = write_port.write(mem::TrafficClass::DelayStream, address, encoded_.data() + from, len, t);
  });
  used_ += n;
  bytes_written_ += n;
  max_used_ = std::max(max_used_, used_);
  entry.bytes = n;
  entries_.push_back(std::move(entry));
  changed_.notify(sc_core::SC_ZERO_TIME);
  return t;
}

bool DelayStream::isClassified(const VolumeWork* volume) const {
  return std::find(classified_.begin(), classified_.end(), volume) != classified_.end();
}

void DelayStream::readProcess() {
  for (;;) {
    while (reader.empty()) wait(reader.arrived());
    ::tlm::tlm_generic_payload& p = reader.front();
    auto* x = p.get_extension<DelayStreamExtension>();
    if (!x || !p.is_read() || p.get_address() != DelayStreamRegisters::kEntry) {
      p.set_response_status(!x            ? ::tlm::TLM_GENERIC_ERROR_RESPONSE
                            : p.is_read() ? ::tlm::TLM_ADDRESS_ERROR_RESPONSE
                                          : ::tlm::TLM_COMMAND_ERROR_RESPONSE);
      reader.respond();
      continue;
    }
    if (p.get_data_length() < DelayStreamRegisters::kTriangleBytes) {
      p.set_response_status(::tlm::TLM_BURST_ERROR_RESPONSE);
      reader.respond();
      continue;
    }
    while (!answerRead(p, *x)) wait(changed_);
  }
}

bool DelayStream::answerRead(::tlm::tlm_generic_payload& p, DelayStreamExtension& x) {
  while (!entries_.empty() && entries_.front().kind == RingEntryKind::FrameBegin) {
    entries_.pop_front();
    decoder_.reset();
  }
  const VolumeWork* v = x.volume;
  if (duplicate_ && duplicate_->entry.volume == v) {
    answerDuplicate(p, x);
    return true;
  }
  const bool classified = isClassified(v);
  const bool entry_ready = !entries_.empty() && entries_.front().volume == v;
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
  if (!entry_ready) {
    if (!classified) return false;
    // Every entry of the volume has been read.
    classified_.erase(std::find(classified_.begin(), classified_.end(), v));
    if (started_early_ == v) started_early_ = nullptr;
    x.volume_end = true;
    x.classified = true;
    x.length = 0;
    reader.respond();
    return true;
  }
  // A volume's entries wait until it is classified, unless the ring is full.
  if (!classified && started_early_ != v) {
    if (!writer_waiting_) return false;
    started_early_ = v;
    ++volumes_started_early_;
    unitCoverage().delay_stream.sample(1);
  }
  RingEntry entry = std::move(entries_.front());
  entries_.pop_front();
  const std::uint32_t n = entry.bytes;
  ring_bytes_.resize(n);
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  forEachPiece(head_, n, [&](std::uint64_t address, std::uint64_t from, std::uint32_t len) {
    t = read_port.read(mem::TrafficClass::DelayStream, address, ring_bytes_.data() + from, len, t);
  });
  head_ = (head_ + n) % capacity_;
  used_ -= n;
  bytes_read_ += n;
  space_freed_.notify(sc_core::SC_ZERO_TIME);
  x.classified = classified;
  x.volume_end = false;
  if (!decode(entry, p, x)) p.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
  const bool triangle = entry.kind == RingEntryKind::Triangle;
  if (triangle && dropped_.fire()) return answerRead(p, x);
  if (triangle && duplicated_.fire()) {
    duplicate_ = Duplicate{entry, {}};
    std::memcpy(duplicate_->triangle.v.data(), p.get_data_ptr(), sizeof duplicate_->triangle.v);
  }
  x.entry = std::move(entry);
  reader.respond(t);
  return true;
}

void DelayStream::answerDuplicate(::tlm::tlm_generic_payload& p, DelayStreamExtension& x) {
  std::memcpy(p.get_data_ptr(), duplicate_->triangle.v.data(), sizeof duplicate_->triangle.v);
  x.length = DelayStreamRegisters::kTriangleBytes;
  x.classified = isClassified(x.volume);
  x.volume_end = false;
  x.entry = std::move(duplicate_->entry);
  duplicate_.reset();
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
  reader.respond();
}

bool DelayStream::decode(const RingEntry& entry, ::tlm::tlm_generic_payload& p,
                         DelayStreamExtension& x) {
  if (entry.kind == RingEntryKind::RenderState) {
    x.length = DelayStreamRegisters::kWordBytes;
    std::memcpy(p.get_data_ptr(), ring_bytes_.data(),
                std::min<std::size_t>(DelayStreamRegisters::kWordBytes, ring_bytes_.size()));
    return ring_bytes_.size() == golden::DelayStreamEncoder::kStateBytes;
  }
  std::size_t consumed = 0;
  const auto t = decoder_.decodeTriangle(ring_bytes_.data(), ring_bytes_.size(), consumed);
  if (!t || consumed != ring_bytes_.size()) return false;
  x.length = DelayStreamRegisters::kTriangleBytes;
  std::memcpy(p.get_data_ptr(), t->v.data(), sizeof t->v);
  return true;
}

std::vector<mem::Statistic> DelayStream::statistics() const {
  return {
      {"capacity", "bytes", "size of the ring buffer", static_cast<double>(capacity_),
       mem::StatisticKind::Constant},
      {"bytes_written", "bytes", "bytes written to the ring (compressed triangles, state words)",
       static_cast<double>(bytes_written_)},
      {"bytes_read", "bytes", "bytes read back from the ring for Stage 2",
       static_cast<double>(bytes_read_)},
      {"max_occupancy", "bytes", "most bytes held at once", static_cast<double>(max_used_),
       mem::StatisticKind::Maximum},
      {"full_waits", "count", "entries of Stage 1's that found the ring full and waited",
       static_cast<double>(full_waits_)},
      {"volumes_classified", "count", "volumes whose classification Stage 1 reported complete",
       static_cast<double>(volumes_classified_)},
      {"volumes_started_early", "count",
       "volumes whose entries went to Stage 2 before their classification was complete",
       static_cast<double>(volumes_started_early_)},
  };
}

void DelayStream::closeFrame() {
  bytes_written_ = bytes_read_ = full_waits_ = 0;
  volumes_classified_ = volumes_started_early_ = 0;
  max_used_ = used_;
}

}  // namespace hsvsim::modules
