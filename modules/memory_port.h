#pragma once
// A unit's initiator socket to the memory system. Timed accesses carry their traffic class
// and go out with the unit's local time (loosely timed, temporal decoupling); up to
// `outstanding` of them may be in flight, so a unit waits for memory only when that many
// are, as a unit with a request queue of that depth would (docs/hardware.md). Debug
// accesses move data without time, for fast clears and instrumentation.

#include <cstdint>
#include <deque>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "tlm/payload_pool.h"
#include "tlm/traffic_class.h"

namespace hsvsim::hw {

class MemoryPort {
 public:
  MemoryPort(const char* name, std::uint32_t outstanding);

  tlm_utils::simple_initiator_socket<MemoryPort> socket;

  // Times are the unit's local offsets from sc_time_stamp(). Issues the access at `now`
  // and returns when the unit may go on: now, or the completion of the oldest request
  // when the queue is full.
  sc_core::sc_time read(mem::TrafficClass traffic, std::uint64_t address, void* data,
                        std::uint32_t length, const sc_core::sc_time& now);
  sc_core::sc_time write(mem::TrafficClass traffic, std::uint64_t address, const void* data,
                         std::uint32_t length, const sc_core::sc_time& now);
  // The completion of every request in flight (at least now); empties the queue.
  sc_core::sc_time drain(const sc_core::sc_time& now);

  void peek(std::uint64_t address, void* data, std::uint32_t length);
  void poke(std::uint64_t address, const void* data, std::uint32_t length);

  std::uint64_t transactions() const { return transactions_; }

 private:
  sc_core::sc_time access(bool write, mem::TrafficClass traffic, std::uint64_t address,
                          unsigned char* data, std::uint32_t length, const sc_core::sc_time& now);
  void debug(bool write, std::uint64_t address, unsigned char* data, std::uint32_t length);

  std::uint32_t outstanding_;
  std::deque<sc_core::sc_time> in_flight_;  // absolute completion times, in issue order
  mem::PayloadPool pool_;
  std::uint64_t transactions_ = 0;
};

}  // namespace hsvsim::hw
