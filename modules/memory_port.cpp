#include "modules/memory_port.h"

#include <algorithm>
#include <string>

#include "tlm/payload_setup.h"

namespace hsvsim::hw {
namespace {

std::string describe(const tlm::tlm_generic_payload& p) {
  return std::string(p.is_write() ? "write" : "read") + " of " +
         std::to_string(p.get_data_length()) + " bytes at 0x" +
         [&] {
           char buf[32];
           std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(p.get_address()));
           return std::string(buf);
         }() +
         ": " + p.get_response_string();
}

}  // namespace

MemoryPort::MemoryPort(const char* name, std::uint32_t outstanding)
    : socket(name), outstanding_(std::max<std::uint32_t>(1, outstanding)) {}

sc_core::sc_time MemoryPort::access(bool write, mem::TrafficClass traffic, std::uint64_t address,
                                    unsigned char* data, std::uint32_t length,
                                    const sc_core::sc_time& now) {
  tlm::tlm_generic_payload* p = pool_.acquire(traffic);
  mem::setUpAccess(*p, write, address, data, length);
  sc_core::sc_time done = now;
  socket->b_transport(*p, done);
  if (!p->is_response_ok()) {
    SC_REPORT_ERROR(socket.name(), describe(*p).c_str());
  }
  p->release();
  ++transactions_;
  const sc_core::sc_time& stamp = sc_core::sc_time_stamp();
  in_flight_.push_back(stamp + done);
  sc_core::sc_time go_on = now;
  if (in_flight_.size() > outstanding_) {
    if (in_flight_.front() > stamp + now) go_on = in_flight_.front() - stamp;
    in_flight_.pop_front();
  }
  return go_on;
}

sc_core::sc_time MemoryPort::read(mem::TrafficClass traffic, std::uint64_t address, void* data,
                                  std::uint32_t length, const sc_core::sc_time& now) {
  return access(false, traffic, address, static_cast<unsigned char*>(data), length, now);
}

sc_core::sc_time MemoryPort::write(mem::TrafficClass traffic, std::uint64_t address,
                                   const void* data, std::uint32_t length,
                                   const sc_core::sc_time& now) {
  // The target only reads a write's data.
  return access(true, traffic, address,
                const_cast<unsigned char*>(static_cast<const unsigned char*>(data)), length, now);
}

sc_core::sc_time MemoryPort::drain(const sc_core::sc_time& now) {
  const sc_core::sc_time& stamp = sc_core::sc_time_stamp();
  sc_core::sc_time last = now;
  for (const sc_core::sc_time& t : in_flight_) {
    if (t > stamp + last) last = t - stamp;
  }
  in_flight_.clear();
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

}  // namespace hsvsim::hw
