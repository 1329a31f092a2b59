#include "tlm/cache.h"

#include <algorithm>
#include <cstring>

#include "tlm/payload_checks.h"
#include "tlm/payload_setup.h"
#include "tlm/traffic_extension.h"
#include "tlm/traffic_statistics.h"

namespace hsvsim::mem {

Cache::Cache(const sc_core::sc_module_name& name, const config::CacheConfig& config,
             config::TimingMode mode, ArmedFault fault)
    : sc_core::sc_module(name),
      target_socket("target_socket"),
      initiator_socket("initiator_socket"),
      config_(config),
      sets_(config.size_bytes / (config.line_bytes * config.ways)),
      lines_(std::size_t{sets_} * config.ways),
      data_(std::size_t{config.size_bytes}, 0),
      pool_(sc_core::sc_module::name()),
      dropped_writeback_(fault, kCacheDropsWriteBack),
      coverage_(cacheCoverage()),
      coverage_row_(cacheCoverageRow(basename())),
      done_(this, &Cache::respond),
      responses_(
          [this](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& delay) {
            return target_socket->nb_transport_bw(p, phase, delay);
          }),
      freed_("freed"),
      arrival_("arrival") {
  target_socket.register_b_transport(this, &Cache::b_transport);
  target_socket.register_transport_dbg(this, &Cache::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &Cache::get_direct_mem_ptr);
  hit_time_ = cyclesToTime(config.hit_cycles);
  while ((1u << line_shift_) < config.line_bytes) ++line_shift_;
  while ((1u << set_shift_) < sets_) ++set_shift_;
  if (mode == config::TimingMode::ApproximatelyTimed) {
    target_socket.register_nb_transport_fw(this, &Cache::nb_transport_fw);
    initiator_socket.register_nb_transport_bw(this, &Cache::nb_transport_bw);
    mshrs_.resize(config.mshrs);
    for (Mshr& m : mshrs_) {
      m.fill.resize(config.line_bytes);
      m.written.resize(config.line_bytes);
    }
    write_buffer_.resize(config.write_buffer);
    for (WriteBufferEntry& w : write_buffer_) w.data.resize(config.line_bytes);
    memory_requests_ = std::make_unique<RequestSender>(
        [this](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& d) {
          return initiator_socket->nb_transport_fw(p, phase, d);
        },
        [](::tlm::tlm_generic_payload&) {},
        [this](::tlm::tlm_generic_payload& p) { memoryResponded(p); });
    SC_HAS_PROCESS(Cache);
    SC_METHOD(handleMemoryResponses);
    sensitive << arrival_;
    dont_initialize();
  }
}

std::size_t Cache::findLine(std::size_t set, std::uint64_t tag) const {
  for (std::size_t way = 0; way < config_.ways; ++way) {
    const Line& l = lines_[lineIndex(set, way)];
    if ((l.valid || l.filling) && l.tag == tag) return lineIndex(set, way);
  }
  return lines_.size();
}

std::size_t Cache::victimLine(std::size_t set) const {
  std::size_t victim = lines_.size();
  for (std::size_t way = 0; way < config_.ways; ++way) {
    const std::size_t i = lineIndex(set, way);
    if (lines_[i].filling) continue;
    if (!lines_[i].valid) return i;
    if (victim == lines_.size() || lines_[i].last_use < lines_[victim].last_use) victim = i;
  }
  return victim;
}

sc_core::sc_time Cache::cyclesToTime(std::uint64_t cycles) const {
  return sc_core::sc_time(static_cast<double>(cycles) * 1.0e6 / config_.clock_mhz, sc_core::SC_PS);
}

void Cache::takeWriteBufferEntry(sc_core::sc_time& delay) {
  const sc_core::sc_time& now = sc_core::sc_time_stamp();
  while (!write_backs_ending_.empty() && write_backs_ending_.top() <= now + delay) {
    write_backs_ending_.pop();
  }
  if (write_backs_ending_.size() < config_.write_buffer) return;
  delay = write_backs_ending_.top() - now;
  write_backs_ending_.pop();
}

bool Cache::memoryTransfer(bool write, std::uint64_t address, unsigned char* data,
                           std::uint32_t length, TrafficClass traffic, sc_core::sc_time& delay,
                           ::tlm::tlm_response_status& status) {
  ::tlm::tlm_generic_payload* p = pool_.acquire(traffic);
  setUpAccess(*p, write, address, data, length);
  initiator_socket->b_transport(*p, delay);
  status = p->get_response_status();
  p->release();
  if (status != ::tlm::TLM_OK_RESPONSE) return false;
  (write ? stats_.memory_bytes_written : stats_.memory_bytes_read) += length;
  return true;
}

bool Cache::accessLine(std::uint64_t address, unsigned char* data, std::uint32_t length, bool write,
                       TrafficClass traffic, sc_core::sc_time& delay,
                       ::tlm::tlm_response_status& status) {
  // Line size and set count are powers of two (validate): shifts and masks, not divisions.
  const std::uint64_t line_number = address >> line_shift_;
  const std::uint32_t offset = static_cast<std::uint32_t>(address & (config_.line_bytes - 1));
  const std::size_t set = setOf(line_number);
  const std::uint64_t tag = tagOf(line_number);
  delay += hit_time_;

  std::size_t index = findLine(set, tag);
  const bool hit = index != lines_.size();
  if (write) {
    record(hit ? kCacheWriteHit : kCacheWriteMiss);
  } else {
    record(hit ? kCacheReadHit : kCacheReadMiss);
  }

  if (!hit) {
    if (write && !config_.write_allocate) {
      return memoryTransfer(true, address, data, length, traffic, delay, status);
    }
    index = victimLine(set);
    Line& victim = lines_[index];
    const std::uint64_t line_base = line_number * config_.line_bytes;
    if (victim.valid && victim.dirty && !dropped_writeback_.fire()) {
      record(kCacheDirtyEviction);
      // The victim leaves through the write buffer, as approximately timed: its write-back
      // goes to memory when the miss does and the fill does not wait for it.
      takeWriteBufferEntry(delay);
      sc_core::sc_time written = delay;
      if (!memoryTransfer(true, lineBase(index), lineData(index), config_.line_bytes,
                          victim.traffic, written, status)) {
        return false;
      }
      write_backs_ending_.push(sc_core::sc_time_stamp() + written);
    }
    victim = Line{};
    // A write that covers the whole line needs no fill.
    if (!(write && length == config_.line_bytes)) {
      ++stats_.fills;
      if (!memoryTransfer(false, line_base, lineData(index), config_.line_bytes, traffic, delay,
                          status)) {
        return false;
      }
    }
    victim.valid = true;
    victim.tag = tag;
    victim.traffic = traffic;
  }

  Line& line = lines_[index];
  line.last_use = ++use_clock_;
  if (write) {
    std::memcpy(lineData(index) + offset, data, length);
    if (config_.write_back) {
      line.dirty = true;
    } else if (!memoryTransfer(true, address, data, length, traffic, delay, status)) {
      return false;
    }
  } else {
    std::memcpy(data, lineData(index) + offset, length);
  }
  return true;
}

void Cache::b_transport(::tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  const PayloadCheck check = checkPayloadShape(p);
  if (check.reason) {
    refuse(name(), p, check);
    return;
  }
  const TrafficClass traffic = trafficClassOf(p);
  const bool write = p.is_write();
  std::uint64_t address = p.get_address();
  unsigned char* data = p.get_data_ptr();
  std::uint32_t remaining = p.get_data_length();
  ::tlm::tlm_response_status status = ::tlm::TLM_OK_RESPONSE;
  serving_ = p.get_extension<TrafficExtension>();
  // The lines of one request are looked up together, as approximately timed: each from the
  // request's arrival, its misses in flight at once; the request ends with its last line.
  const sc_core::sc_time arrival = delay;
  while (remaining > 0) {
    const std::uint32_t in_line =
        config_.line_bytes - static_cast<std::uint32_t>(address & (config_.line_bytes - 1));
    const std::uint32_t n = std::min(remaining, in_line);
    sc_core::sc_time line_done = arrival;
    const bool served = accessLine(address, data, n, write, traffic, line_done, status);
    delay = std::max(delay, line_done);
    if (!served) {
      serving_ = nullptr;
      p.set_response_status(status);
      return;
    }
    address += n;
    data += n;
    remaining -= n;
  }
  serving_ = nullptr;
  (write ? stats_.bytes_written : stats_.bytes_read)[static_cast<std::size_t>(traffic)] +=
      p.get_data_length();
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
}

unsigned int Cache::transport_dbg(::tlm::tlm_generic_payload& p) {
  const unsigned int n = initiator_socket->transport_dbg(p);
  if (p.get_response_status() != ::tlm::TLM_OK_RESPONSE) return n;
  // Cached lines hold the latest data: overlay them on reads, update them on writes.
  const std::uint64_t begin = p.get_address(), end = begin + p.get_data_length();
  auto overlay = [&](std::size_t i, std::uint64_t base) {
    const std::uint64_t lo = std::max(begin, base), hi = std::min(end, base + config_.line_bytes);
    if (lo >= hi) return;
    unsigned char* cached = lineData(i) + (lo - base);
    unsigned char* payload = p.get_data_ptr() + (lo - begin);
    if (lines_[i].filling) {
      // Only the bytes written since the fill left are newer than memory's.
      std::uint8_t* written = &mshrFilling(i).written[lo - base];
      for (std::uint64_t b = 0; b < hi - lo; ++b) {
        if (p.is_write()) {
          cached[b] = payload[b];
          written[b] = 1;
        } else if (written[b]) {
          payload[b] = cached[b];
        }
      }
    } else if (p.is_read()) {
      std::memcpy(payload, cached, hi - lo);
    } else {
      std::memcpy(cached, payload, hi - lo);
    }
  };
  const std::uint64_t first_line = begin / config_.line_bytes;
  const std::uint64_t last_line = end == begin ? first_line : (end - 1) / config_.line_bytes;
  if (last_line - first_line + 1 < sets_) {
    // A short range: look up each of its lines in its set.
    for (std::uint64_t line = first_line; line <= last_line && end > begin; ++line) {
      const std::size_t set = setOf(line);
      for (std::size_t way = 0; way < config_.ways; ++way) {
        const std::size_t i = lineIndex(set, way);
        const Line& l = lines_[i];
        if ((l.valid || l.filling) && l.tag == tagOf(line)) overlay(i, line * config_.line_bytes);
      }
    }
    return n;
  }
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].valid || lines_[i].filling) overlay(i, lineBase(i));
  }
  return n;
}

void Cache::record(CacheEvent event) {
  if (coverage_row_ != kNotCovered) coverage_.sample(coverage_row_, event);
  if (serving_) {
    serving_->through_cache = true;
    serving_->missed = serving_->missed || event == kCacheReadMiss || event == kCacheWriteMiss;
  }
  switch (event) {
    case kCacheReadHit:
      ++stats_.read_hits;
      break;
    case kCacheReadMiss:
      ++stats_.read_misses;
      break;
    case kCacheWriteHit:
      ++stats_.write_hits;
      break;
    case kCacheWriteMiss:
      ++stats_.write_misses;
      break;
    case kCacheMergedMiss:
      ++stats_.merged_misses;
      break;
    case kCacheDirtyEviction:
      ++stats_.writebacks;
      break;
    case kCacheRequestDelayed:
      ++stats_.requests_delayed;
      break;
  }
}

void Cache::flush(sc_core::sc_time& delay) {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    Line& l = lines_[i];
    if (!l.valid || !l.dirty) continue;
    if (dropped_writeback_.fire()) {
      l.dirty = false;
      continue;
    }
    ::tlm::tlm_response_status status;
    ++stats_.writebacks;
    if (!memoryTransfer(true, lineBase(i), lineData(i), config_.line_bytes, l.traffic, delay,
                        status)) {
      SC_REPORT_ERROR(name(), "memory refused a write-back during flush");
      return;
    }
    l.dirty = false;
  }
}

CacheStats& CacheStats::operator+=(const CacheStats& o) {
  read_hits += o.read_hits;
  read_misses += o.read_misses;
  write_hits += o.write_hits;
  write_misses += o.write_misses;
  fills += o.fills;
  writebacks += o.writebacks;
  for (std::size_t c = 0; c < kTrafficClassCount; ++c) {
    bytes_read[c] += o.bytes_read[c];
    bytes_written[c] += o.bytes_written[c];
  }
  memory_bytes_read += o.memory_bytes_read;
  memory_bytes_written += o.memory_bytes_written;
  merged_misses += o.merged_misses;
  requests_delayed += o.requests_delayed;
  return *this;
}

CacheStats Cache::runStats() const {
  CacheStats s = earlier_;
  s += stats_;
  return s;
}

void Cache::closeFrame() {
  earlier_ += stats_;
  stats_ = CacheStats{};
}

std::vector<Statistic> Cache::statistics() const {
  std::vector<Statistic> out;
  appendTrafficBytes(out, stats_.bytes_read, stats_.bytes_written, "bytes the units read",
                     "bytes the units wrote");
  auto add = [&](const char* name, const char* unit, const char* what, std::uint64_t v) {
    out.push_back({name, unit, what, static_cast<double>(v)});
  };
  add("read_hits", "accesses", "line accesses of reads that hit", stats_.read_hits);
  add("read_misses", "accesses", "line accesses of reads that missed", stats_.read_misses);
  add("write_hits", "accesses", "line accesses of writes that hit", stats_.write_hits);
  add("write_misses", "accesses", "line accesses of writes that missed", stats_.write_misses);
  add("fills", "lines", "lines read from memory", stats_.fills);
  add("writebacks", "lines", "dirty lines written back to memory", stats_.writebacks);
  add("memory_bytes_read", "bytes", "bytes read from memory", stats_.memory_bytes_read);
  add("memory_bytes_written", "bytes", "bytes written to memory", stats_.memory_bytes_written);
  if (!mshrs_.empty()) {
    add("merged_misses", "accesses", "misses that joined a fill already on its way",
        stats_.merged_misses);
    add("requests_delayed", "count",
        "requests whose END_REQ waited for a miss register, a victim or the write buffer",
        stats_.requests_delayed);
  }
  return out;
}

void Cache::invalidate() {
  for (Line& l : lines_) l = Line{};
}

}  // namespace hsvsim::mem
