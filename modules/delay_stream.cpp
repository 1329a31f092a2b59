#include "modules/delay_stream.h"

#include <algorithm>

namespace hsvsim::hw {
DelayStream::DelayStream(const sc_core::sc_module_name& name, const FrameLayout& layout,
                         std::uint32_t outstanding, mem::TimingMode mode)
    : sc_core::sc_module(name),
      write_port("write_port", outstanding, mode),
      read_port("read_port", outstanding, mode),
      base_(layout.ringBase()),
      capacity_(layout.ringBytes()),
      changed_("changed") {}

void DelayStream::setWriterWaiting(bool waiting) {
  if (waiting && !writer_waiting_) ++full_waits_;
  writer_waiting_ = waiting;
  changed_.notify(sc_core::SC_ZERO_TIME);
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

sc_core::sc_time DelayStream::push(RingEntry entry, const std::vector<std::uint8_t>& bytes,
                                   const sc_core::sc_time& now) {
  if (!fits(bytes.size())) SC_REPORT_FATAL(name(), "push() of an entry that does not fit");
  sc_core::sc_time t = now;
  forEachPiece(head_ + used_, bytes.size(),
               [&](std::uint64_t address, std::uint64_t from, std::uint32_t len) {
                 t = write_port.write(mem::TrafficClass::DelayStream, address, bytes.data() + from,
                                      len, t);
               });
  used_ += bytes.size();
  bytes_written_ += bytes.size();
  max_used_ = std::max(max_used_, used_);
  entry.bytes = static_cast<std::uint32_t>(bytes.size());
  entries_.push_back(std::move(entry));
  changed_.notify(sc_core::SC_ZERO_TIME);
  return t;
}

sc_core::sc_time DelayStream::pop(RingEntry& entry, std::vector<std::uint8_t>& bytes,
                                  const sc_core::sc_time& now) {
  if (entries_.empty()) SC_REPORT_FATAL(name(), "pop() from an empty delay stream");
  entry = std::move(entries_.front());
  entries_.pop_front();
  bytes.resize(entry.bytes);
  sc_core::sc_time t = now;
  forEachPiece(
      head_, entry.bytes, [&](std::uint64_t address, std::uint64_t from, std::uint32_t len) {
        t = read_port.read(mem::TrafficClass::DelayStream, address, bytes.data() + from, len, t);
      });
  head_ = (head_ + entry.bytes) % capacity_;
  used_ -= entry.bytes;
  bytes_read_ += entry.bytes;
  changed_.notify(sc_core::SC_ZERO_TIME);
  return t;
}

std::vector<mem::Statistic> DelayStream::statistics() const {
  return {
      {"capacity", "bytes", "size of the ring buffer", static_cast<double>(capacity_)},
      {"bytes_written", "bytes", "bytes Stage 1 wrote (compressed triangles, state words)",
       static_cast<double>(bytes_written_)},
      {"bytes_read", "bytes", "bytes Stage 2 read back", static_cast<double>(bytes_read_)},
      {"max_occupancy", "bytes", "most bytes held at once", static_cast<double>(max_used_)},
      {"full_waits", "count", "times Stage 1 found the ring full and waited",
       static_cast<double>(full_waits_)},
  };
}

}  // namespace hsvsim::hw
