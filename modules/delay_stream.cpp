#include "modules/delay_stream.h"

#include <algorithm>
#include <cstring>

#include "modules/unit_coverage.h"

namespace hsvsim::modules {

DelayStream::DelayStream(const sc_core::sc_module_name& name, const FrameLayout& layout,
                         std::uint32_t outstanding, config::TimingMode mode, mem::ArmedFault fault,
                         std::uint32_t history_entries)
    : DelayStreamController(name, outstanding, mode),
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
    if (isWriterRequest(p)) {
      serveWrite(p, *p.get_extension<DelayStreamExtension>());
    } else {
      writer.respond();
    }
  }
}

void DelayStream::serveWrite(::tlm::tlm_generic_payload& p, DelayStreamExtension& x) {
  if (p.get_address() == DelayStreamRegisters::kClassified) {
    entries_.markClassified(x.volume);
    changed_.notify(sc_core::SC_ZERO_TIME);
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
  entry.kind = entryKindAt(p.get_address());
  return encodeRingEntry(encoder_, entry.kind, p.get_data_ptr(), &encoded_);
}

sc_core::sc_time DelayStream::append(RingEntry entry) {
  const auto n = static_cast<std::uint32_t>(encoded_.size());
  if (!fits(n)) {
    // The ring is full: the reader may now start on a volume that is not yet classified.
    ++counts_.full_waits;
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
  counts_.bytes_written += n;
  counts_.max_used = std::max(counts_.max_used, used_);
  entry.bytes = n;
  entries_.push(std::move(entry));
  changed_.notify(sc_core::SC_ZERO_TIME);
  return t;
}

void DelayStream::readProcess() {
  for (;;) {
    while (reader.empty()) wait(reader.arrived());
    ::tlm::tlm_generic_payload& p = reader.front();
    if (!isReaderRequest(p)) {
      reader.respond();
      continue;
    }
    while (!answerRead(p, *p.get_extension<DelayStreamExtension>())) wait(changed_);
  }
}

bool DelayStream::answerRead(::tlm::tlm_generic_payload& p, DelayStreamExtension& x) {
  if (entries_.skipFrameBegins() > 0) decoder_.reset();
  const VolumeWork* v = x.volume;
  if (duplicate_ && duplicate_->entry.volume == v) {
    answerDuplicate(p, x);
    return true;
  }
  const bool classified = entries_.isClassified(v);
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
  switch (entries_.next(v, writer_waiting_)) {
    case RingEntries::Next::Wait:
      return false;
    case RingEntries::Next::VolumeEnd:
      x.volume_end = true;
      x.classified = true;
      x.length = 0;
      reader.respond();
      return true;
    case RingEntries::Next::Entry:
      break;
  }
  RingEntry entry = entries_.take();
  const std::uint32_t n = entry.bytes;
  ring_bytes_.resize(n);
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  forEachPiece(head_, n, [&](std::uint64_t address, std::uint64_t from, std::uint32_t len) {
    t = read_port.read(mem::TrafficClass::DelayStream, address, ring_bytes_.data() + from, len, t);
  });
  head_ = (head_ + n) % capacity_;
  used_ -= n;
  counts_.bytes_read += n;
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
  x.classified = entries_.isClassified(x.volume);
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
  return statisticsOf(capacity_, counts_, entries_);
}

void DelayStream::closeFrame() {
  counts_ = {};
  counts_.max_used = used_;
  entries_.closeFrame();
}

}  // namespace hsvsim::modules
