#include "modules/memory_port.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "tlm/payload_setup.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {
namespace {

std::string describe(const tlm::tlm_generic_payload& p) {
  char address[32];
  std::snprintf(address, sizeof address, "%llx", static_cast<unsigned long long>(p.get_address()));
  return std::string(p.is_write() ? "write" : "read") + " of " +
         std::to_string(p.get_data_length()) + " bytes at 0x" + address + ": " +
         p.get_response_string();
}

}  // namespace

MemoryPort::MemoryPort(const char* name, std::uint32_t outstanding, config::TimingMode mode)
    : socket(name),
      outstanding_(std::max<std::uint32_t>(1, outstanding)),
      mode_(mode),
      pool_(socket.name()) {
  if (mode_ == config::TimingMode::ApproximatelyTimed) {
    socket.register_nb_transport_bw(this, &MemoryPort::nb_transport_bw);
    sender_ = std::make_unique<mem::RequestSender>(
        [this](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& d) {
          return socket->nb_transport_fw(p, phase, d);
        },
        [this](::tlm::tlm_generic_payload& p) {
          if (&p == awaiting_end_req_) awaiting_end_req_ = nullptr;
          accepted_.notify();
        },
        [this](::tlm::tlm_generic_payload& p) { responded(p); });
  }
}

sc_core::sc_time MemoryPort::accessLooselyTimed(bool write, mem::TrafficClass traffic,
                                                std::uint64_t address, unsigned char* data,
                                                std::uint32_t length, const sc_core::sc_time& now) {
  tlm::tlm_generic_payload* p = pool_.acquire(traffic);
  mem::setUpAccess(*p, write, address, data, length);
  sc_core::sc_time done = now;
  socket->b_transport(*p, done);
  if (!p->is_response_ok()) SC_REPORT_ERROR(socket.name(), describe(*p).c_str());
  const sc_core::sc_time& stamp = sc_core::sc_time_stamp();
  trace(*p, stamp + now, stamp + done);
  p->release();
  in_flight_.push_back({next_sequence_, stamp + done, nullptr, {}, {}});
  sc_core::sc_time go_on = now;
  if (in_flight_.size() > outstanding_) {
    if (in_flight_.front().done > stamp + now) go_on = in_flight_.front().done - stamp;
    in_flight_.pop_front();
  }
  queue_wait_ += go_on - now;
  return go_on;
}

void MemoryPort::accessApproximatelyTimed(bool write, mem::TrafficClass traffic,
                                          std::uint64_t address, unsigned char* data,
                                          std::uint32_t length) {
  // A copy: the kernel's time moves on during the waits.
  // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
  const sc_core::sc_time start = sc_core::sc_time_stamp();
  while (in_flight_.size() >= outstanding_) sc_core::wait(responded_);
  tlm::tlm_generic_payload* p = pool_.acquire(traffic);
  InFlight f{next_sequence_, sc_core::SC_ZERO_TIME, p, {}, start};
  if (write) {
    // The unit may reuse its buffer at once; the data must not change until the response.
    if (!spare_.empty()) {
      f.written.swap(spare_.back());
      spare_.pop_back();
    }
    f.written.assign(data, data + length);
    data = f.written.data();
  }
  mem::setUpAccess(*p, write, address, data, length);
  in_flight_.push_back(std::move(f));
  awaiting_end_req_ = p;
  sender_->send(*p);
  while (awaiting_end_req_) sc_core::wait(accepted_);
  queue_wait_ += sc_core::sc_time_stamp() - start;
}

sc_core::sc_time MemoryPort::access(bool write, mem::TrafficClass traffic, std::uint64_t address,
                                    unsigned char* data, std::uint32_t length,
                                    const sc_core::sc_time& now, Ticket& ticket) {
  ++transactions_;
  last_address_ = address;
  ticket.sequence = next_sequence_;
  if (mode_ == config::TimingMode::LooselyTimed) {
    const sc_core::sc_time go_on = accessLooselyTimed(write, traffic, address, data, length, now);
    ++next_sequence_;
    return go_on;
  }
  accessApproximatelyTimed(write, traffic, address, data, length);
  ++next_sequence_;
  return now;
}

::tlm::tlm_sync_enum MemoryPort::nb_transport_bw(::tlm::tlm_generic_payload& p,
                                                 ::tlm::tlm_phase& phase, sc_core::sc_time& delay) {
  return sender_->backward(p, phase, delay);
}

void MemoryPort::responded(::tlm::tlm_generic_payload& p) {
  if (!p.is_response_ok()) SC_REPORT_ERROR(socket.name(), describe(p).c_str());
  const auto it = std::find_if(in_flight_.begin(), in_flight_.end(),
                               [&](const InFlight& f) { return f.payload == &p; });
  if (it != in_flight_.end()) {
    trace(p, it->issued, sc_core::sc_time_stamp());
    if (!it->written.empty()) spare_.push_back(std::move(it->written));
    in_flight_.erase(it);
  }
  p.release();
  responded_.notify();
}

void MemoryPort::trace(const ::tlm::tlm_generic_payload& p, const sc_core::sc_time& issued,
                       const sc_core::sc_time& completed) const {
  if (!trace_ || !trace_->covers(p.get_address(), p.get_data_length())) return;
  mem::TransactionTrace& t = *trace_;
  const std::string name = socket.name();
  const auto dot = name.rfind('.');
  const auto* e = p.get_extension<mem::TrafficExtension>();
  t.record(mem::TraceTransaction{issued.to_seconds() * 1e9, name.substr(0, dot),
                                 name.substr(dot + 1), p.is_write(), p.get_address(),
                                 p.get_data_length(),
                                 std::string(mem::trafficClassName(mem::trafficClassOf(p))),
                                 (completed - issued).to_seconds() * 1e9,
                                 e && e->through_cache ? (e->missed ? "miss" : "hit") : ""});
}

std::size_t MemoryPort::requestsInFlight() const {
  if (mode_ == config::TimingMode::ApproximatelyTimed) return in_flight_.size();
  const sc_core::sc_time& now = sc_core::sc_time_stamp();
  return static_cast<std::size_t>(std::count_if(in_flight_.begin(), in_flight_.end(),
                                                [&](const InFlight& f) { return f.done > now; }));
}

bool MemoryPort::inFlight(std::uint64_t sequence) const {
  return std::any_of(in_flight_.begin(), in_flight_.end(),
                     [&](const InFlight& f) { return f.sequence == sequence; });
}

sc_core::sc_time MemoryPort::startRead(mem::TrafficClass traffic, std::uint64_t address, void* data,
                                       std::uint32_t length, const sc_core::sc_time& now,
                                       Ticket& ticket) {
  return access(false, traffic, address, static_cast<unsigned char*>(data), length, now, ticket);
}

sc_core::sc_time MemoryPort::finishRead(const Ticket& ticket, const sc_core::sc_time& now) {
  if (mode_ == config::TimingMode::LooselyTimed) {
    // A read no longer queued was waited for when the queue was full: its data is here.
    // Every access joins the queue and the oldest leave first, so the sequences in it are
    // consecutive.
    if (in_flight_.empty() || ticket.sequence < in_flight_.front().sequence) return now;
    const std::uint64_t index = ticket.sequence - in_flight_.front().sequence;
    if (index >= in_flight_.size()) return now;
    const InFlight& f = in_flight_[index];
    const sc_core::sc_time& stamp = sc_core::sc_time_stamp();
    if (f.done <= stamp + now) return now;
    data_wait_ += f.done - stamp - now;
    return f.done - stamp;
  }
  // A copy: the kernel's time moves on during the waits.
  // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
  const sc_core::sc_time start = sc_core::sc_time_stamp();
  while (inFlight(ticket.sequence)) sc_core::wait(responded_);
  data_wait_ += sc_core::sc_time_stamp() - start;
  return now;
}

sc_core::sc_time MemoryPort::read(mem::TrafficClass traffic, std::uint64_t address, void* data,
                                  std::uint32_t length, const sc_core::sc_time& now) {
  Ticket ticket;
  return finishRead(ticket, startRead(traffic, address, data, length, now, ticket));
}

sc_core::sc_time MemoryPort::write(mem::TrafficClass traffic, std::uint64_t address,
                                   const void* data, std::uint32_t length,
                                   const sc_core::sc_time& now) {
  // The target only reads a write's data, and has copied it once it ends the request.
  Ticket ticket;
  return access(true, traffic, address,
                const_cast<unsigned char*>(static_cast<const unsigned char*>(data)), length, now,
                ticket);
}

sc_core::sc_time MemoryPort::drain(const sc_core::sc_time& now) {
  if (mode_ == config::TimingMode::ApproximatelyTimed) {
    // A copy: the kernel's time moves on during the waits.
    // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
    const sc_core::sc_time start = sc_core::sc_time_stamp();
    while (!in_flight_.empty()) sc_core::wait(responded_);
    queue_wait_ += sc_core::sc_time_stamp() - start;
    return now;
  }
  const sc_core::sc_time& stamp = sc_core::sc_time_stamp();
  sc_core::sc_time last = now;
  for (const InFlight& f : in_flight_) {
    if (f.done > stamp + last) last = f.done - stamp;
  }
  in_flight_.clear();
  queue_wait_ += last - now;
  return last;
}

void MemoryPort::debug(bool write, std::uint64_t address, unsigned char* data,
                       std::uint32_t length) {
  tlm::tlm_generic_payload p;
  mem::setUpAccess(p, write, address, data, length);
  const unsigned int n = socket->transport_dbg(p);
  if (n != length || !p.is_response_ok()) {
    SC_REPORT_ERROR(socket.name(), ("debug " + describe(p)).c_str());
  }
}

void MemoryPort::peek(std::uint64_t address, void* data, std::uint32_t length) {
  debug(false, address, static_cast<unsigned char*>(data), length);
}

void MemoryPort::poke(std::uint64_t address, const void* data, std::uint32_t length) {
  debug(true, address, const_cast<unsigned char*>(static_cast<const unsigned char*>(data)), length);
}

}  // namespace hsvsim::modules
