// The cache's approximately-timed path (cache.h): miss registers, merging, hit under miss,
// the write buffer and back-pressure.

#include <algorithm>
#include <cstring>

#include "tlm/cache.h"
#include "tlm/payload_checks.h"
#include "tlm/payload_setup.h"
#include "tlm/traffic_extension.h"

namespace hsvsim::mem {

Cache::Mshr& Cache::mshrFilling(std::size_t line) {
  for (Mshr& m : mshrs_) {
    if (m.busy && m.line == line) return m;
  }
  SC_REPORT_FATAL(name(), "a line being filled without its miss register");
  return mshrs_.front();
}

::tlm::tlm_sync_enum Cache::nb_transport_fw(::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase,
                                            sc_core::sc_time& delay) {
  if (!beginsRequest(name(), responses_, p, phase, waiting_.has_value()))
    return ::tlm::TLM_COMPLETED;
  const PayloadCheck check = checkPayloadShape(p);
  if (check.reason) {
    refuse(name(), p, check);
    return ::tlm::TLM_COMPLETED;
  }
  std::size_t index;
  if (free_accesses_.empty()) {
    index = accesses_.size();
    accesses_.emplace_back();
  } else {
    index = free_accesses_.back();
    free_accesses_.pop_back();
  }
  Access& a = accesses_[index];
  a = Access{&p,
             p.get_address(),
             p.get_data_ptr(),
             p.get_data_length(),
             0,
             sc_core::sc_time_stamp() + delay};
  if (!takeParts(index)) {
    record(kCacheRequestDelayed);
    waiting_ = index;
    return ::tlm::TLM_ACCEPTED;
  }
  finishIfDone(index);
  phase = ::tlm::END_REQ;
  delay = sc_core::SC_ZERO_TIME;
  return ::tlm::TLM_UPDATED;
}

bool Cache::takeParts(std::size_t index) {
  serving_ = accesses_[index].payload->get_extension<TrafficExtension>();
  while (accesses_[index].remaining > 0) {
    Access& a = accesses_[index];
    const std::uint32_t in_line =
        config_.line_bytes - static_cast<std::uint32_t>(a.address & (config_.line_bytes - 1));
    const std::uint32_t n = std::min(a.remaining, in_line);
    if (!takePart(index, a.address, a.data, n)) {
      serving_ = nullptr;
      return false;
    }
    Access& taken = accesses_[index];
    taken.address += n;
    taken.data += n;
    taken.remaining -= n;
  }
  serving_ = nullptr;
  const ::tlm::tlm_generic_payload& p = *accesses_[index].payload;
  (p.is_write() ? stats_.bytes_written
                : stats_.bytes_read)[static_cast<std::size_t>(trafficClassOf(p))] +=
      p.get_data_length();
  return true;
}

bool Cache::takePart(std::size_t index, std::uint64_t address, unsigned char* data,
                     std::uint32_t length) {
  const Access& a = accesses_[index];
  const Part part{index,
                  address,
                  data,
                  length,
                  static_cast<std::uint32_t>(address & (config_.line_bytes - 1)),
                  a.payload->is_write(),
                  trafficClassOf(*a.payload),
                  std::max(sc_core::sc_time_stamp(), a.ready)};
  const std::uint64_t line_number = address >> line_shift_;
  const std::size_t set = setOf(line_number);
  const std::uint64_t tag = tagOf(line_number);
  const std::size_t line = findLine(set, tag);
  if (line != lines_.size() && lines_[line].filling) return takePartOfFillingLine(part, line);
  if (line != lines_.size()) return takePartOfHit(part, line);
  if (part.write && !config_.write_allocate) return takePartAround(part);
  return takePartOfMiss(part, set, tag);
}

bool Cache::takePartOfFillingLine(const Part& part, std::size_t line) {
  Access& a = accesses_[part.access];
  Mshr& m = mshrFilling(line);
  if (part.write) {
    // Behind a waiting read the write would change what the read sees: it waits.
    if (!m.readers.empty()) return false;
    if (!config_.write_back && !bufferWrite(part.address, part.data, part.length, part.traffic))
      return false;
    std::memcpy(lineData(line) + part.offset, part.data, part.length);
    std::fill_n(&m.written[part.offset], part.length, 1);
    lines_[line].dirty = config_.write_back;
    record(kCacheWriteMiss);
    a.ready = part.now + hit_time_;
  } else {
    m.readers.push_back({part.access, part.offset, part.length, part.data});
    ++a.waiting_fills;
    record(kCacheReadMiss);
  }
  record(kCacheMergedMiss);
  return true;
}

bool Cache::takePartOfHit(const Part& part, std::size_t line) {
  if (part.write && !config_.write_back &&
      !bufferWrite(part.address, part.data, part.length, part.traffic))
    return false;
  record(part.write ? kCacheWriteHit : kCacheReadHit);
  Line& l = lines_[line];
  l.last_use = ++use_clock_;
  if (part.write) {
    std::memcpy(lineData(line) + part.offset, part.data, part.length);
    l.dirty = l.dirty || config_.write_back;
  } else {
    std::memcpy(part.data, lineData(line) + part.offset, part.length);
  }
  accesses_[part.access].ready = part.now + hit_time_;
  return true;
}

bool Cache::takePartAround(const Part& part) {
  if (!bufferWrite(part.address, part.data, part.length, part.traffic)) return false;
  record(kCacheWriteMiss);
  accesses_[part.access].ready = part.now + hit_time_;
  return true;
}

bool Cache::takePartOfMiss(const Part& part, std::size_t set, std::uint64_t tag) {
  // A miss that allocates: a victim not being filled, a register unless a write covers
  // the whole line, room for the victim's write-back and for a write-through write.
  const std::size_t line = victimLine(set);
  if (line == lines_.size()) return false;
  const bool whole_line = part.write && part.length == config_.line_bytes;
  const auto free_mshr =
      std::find_if(mshrs_.begin(), mshrs_.end(), [](const Mshr& m) { return !m.busy; });
  if (!whole_line && free_mshr == mshrs_.end()) return false;
  const std::size_t buffer_needed = (lines_[line].valid && lines_[line].dirty ? 1 : 0) +
                                    (part.write && !config_.write_back ? 1 : 0);
  const std::size_t buffer_free =
      static_cast<std::size_t>(std::count_if(write_buffer_.begin(), write_buffer_.end(),
                                             [](const WriteBufferEntry& w) { return !w.busy; }));
  if (buffer_free < buffer_needed) return false;

  Line& victim = lines_[line];
  if (victim.valid && victim.dirty && !dropped_writeback_.fire()) {
    record(kCacheDirtyEviction);
    bufferWrite(lineBase(line), lineData(line), config_.line_bytes, victim.traffic);
  }
  record(part.write ? kCacheWriteMiss : kCacheReadMiss);
  victim = Line{};
  victim.tag = tag;
  victim.traffic = part.traffic;
  victim.last_use = ++use_clock_;
  if (whole_line) {
    victim.valid = true;
  } else {
    victim.filling = true;
    Mshr& m = *free_mshr;
    m.busy = true;
    m.line = line;
    std::fill(m.written.begin(), m.written.end(), 0);
    m.readers.clear();
    startFill(line, part.traffic);
  }
  Access& a = accesses_[part.access];
  if (part.write) {
    if (!config_.write_back) bufferWrite(part.address, part.data, part.length, part.traffic);
    std::memcpy(lineData(line) + part.offset, part.data, part.length);
    if (victim.filling) std::fill_n(&mshrFilling(line).written[part.offset], part.length, 1);
    victim.dirty = config_.write_back;
    a.ready = part.now + hit_time_;
  } else {
    mshrFilling(line).readers.push_back({part.access, part.offset, part.length, part.data});
    ++a.waiting_fills;
  }
  return true;
}

bool Cache::bufferWrite(std::uint64_t address, const unsigned char* data, std::uint32_t length,
                        TrafficClass traffic) {
  const auto entry = std::find_if(write_buffer_.begin(), write_buffer_.end(),
                                  [](const WriteBufferEntry& w) { return !w.busy; });
  if (entry == write_buffer_.end()) return false;
  entry->busy = true;
  std::memcpy(entry->data.data(), data, length);
  ::tlm::tlm_generic_payload* p = pool_.acquire(traffic);
  setUpAccess(*p, true, address, entry->data.data(), length);
  memory_requests_->send(*p);
  return true;
}

void Cache::startFill(std::size_t line, TrafficClass traffic) {
  ++stats_.fills;
  ::tlm::tlm_generic_payload* p = pool_.acquire(traffic);
  setUpAccess(*p, false, lineBase(line), mshrFilling(line).fill.data(), config_.line_bytes);
  memory_requests_->send(*p);
}

::tlm::tlm_sync_enum Cache::nb_transport_bw(::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase,
                                            sc_core::sc_time& delay) {
  return memory_requests_->backward(p, phase, delay);
}

void Cache::memoryResponded(::tlm::tlm_generic_payload& p) {
  // Handled after the response call has returned: the payload and a write-buffer entry's
  // data must not change, nor be reused, while the call is in progress.
  arrived_.push_back(&p);
  arrival_.notify(sc_core::SC_ZERO_TIME);
}

void Cache::handleMemoryResponses() {
  std::vector<::tlm::tlm_generic_payload*> arrived;
  arrived.swap(arrived_);
  for (::tlm::tlm_generic_payload* p : arrived) handleMemoryResponse(*p);
}

void Cache::handleMemoryResponse(::tlm::tlm_generic_payload& p) {
  if (!p.is_response_ok()) {
    SC_REPORT_ERROR(name(), ("memory refused a " + std::string(p.is_write() ? "write" : "fill") +
                             ": " + p.get_response_string())
                                .c_str());
  }
  if (p.is_write()) {
    stats_.memory_bytes_written += p.get_data_length();
    for (WriteBufferEntry& w : write_buffer_) {
      if (w.data.data() == p.get_data_ptr()) w.busy = false;
    }
  } else {
    stats_.memory_bytes_read += p.get_data_length();
    fillArrived(p);
  }
  p.release();
  freed_.notify(sc_core::SC_ZERO_TIME);
  retryWaiting();
}

void Cache::fillArrived(::tlm::tlm_generic_payload& fill) {
  const auto m = std::find_if(mshrs_.begin(), mshrs_.end(), [&](const Mshr& r) {
    return r.busy && r.fill.data() == fill.get_data_ptr();
  });
  Line& l = lines_[m->line];
  unsigned char* data = lineData(m->line);
  if (std::find(m->written.begin(), m->written.end(), std::uint8_t{1}) == m->written.end()) {
    std::memcpy(data, m->fill.data(), config_.line_bytes);
  } else {
    for (std::uint32_t b = 0; b < config_.line_bytes; ++b) {
      if (!m->written[b]) data[b] = m->fill[b];
    }
  }
  l.filling = false;
  l.valid = true;
  m->busy = false;
  const sc_core::sc_time ready = sc_core::sc_time_stamp() + hit_time_;
  for (const Waiter& w : m->readers) {
    std::memcpy(w.data, data + w.offset, w.length);
    Access& a = accesses_[w.access];
    a.ready = std::max(a.ready, ready);
    --a.waiting_fills;
    finishIfDone(w.access);
  }
  m->readers.clear();
}

void Cache::finishIfDone(std::size_t index) {
  Access& a = accesses_[index];
  if (a.remaining > 0 || a.waiting_fills > 0 || waiting_ == index) return;
  a.payload->set_response_status(::tlm::TLM_OK_RESPONSE);
  ::tlm::tlm_phase phase = ::tlm::BEGIN_RESP;
  const sc_core::sc_time& now = sc_core::sc_time_stamp();
  done_.notify(*a.payload, phase, a.ready > now ? a.ready - now : sc_core::SC_ZERO_TIME);
  free_accesses_.push_back(index);
}

void Cache::respond(::tlm::tlm_generic_payload& p, const ::tlm::tlm_phase&) {
  responses_.send(p);
}

void Cache::retryWaiting() {
  // A response within the retry (memory completing early) must not retry again.
  if (!waiting_ || retrying_) return;
  const std::size_t index = *waiting_;
  retrying_ = true;
  const bool taken = takeParts(index);
  retrying_ = false;
  if (!taken) return;
  waiting_.reset();
  ::tlm::tlm_generic_payload& p = *accesses_[index].payload;
  finishIfDone(index);
  ::tlm::tlm_phase phase = ::tlm::END_REQ;
  sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
  target_socket->nb_transport_bw(p, phase, zero);
}

bool Cache::anyInFlight() const {
  const bool mshr = std::any_of(mshrs_.begin(), mshrs_.end(), [](const Mshr& m) { return m.busy; });
  const bool buffer = std::any_of(write_buffer_.begin(), write_buffer_.end(),
                                  [](const WriteBufferEntry& w) { return w.busy; });
  return mshr || buffer || !memory_requests_->idle();
}

void Cache::flushAndWait() {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    Line& l = lines_[i];
    if (!l.valid || !l.dirty) continue;
    if (dropped_writeback_.fire()) {
      l.dirty = false;
      continue;
    }
    ++stats_.writebacks;
    while (!bufferWrite(lineBase(i), lineData(i), config_.line_bytes, l.traffic)) {
      sc_core::wait(freed_);
    }
    l.dirty = false;
  }
  while (anyInFlight()) sc_core::wait(freed_);
}

}  // namespace hsvsim::mem
