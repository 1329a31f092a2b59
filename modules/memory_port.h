#pragma once
// A unit's initiator socket to the memory system, in either timing mode
// (docs/hardware.md). A unit keeps up to `outstanding` requests in flight (its request
// queue) and waits when the queue is full; a read's data may be used only once its
// response has arrived, so a unit that wants to hide latency issues reads early
// (startRead) and waits for them when it needs the data (finishRead); writes are posted.
//
// Loosely timed: the accesses go out by b_transport with the unit's local time (temporal
// decoupling) and the port computes, from their annotated completion times, the local time
// at which the unit may go on. Approximately timed: the unit has synchronised (its local
// offset is zero), the port speaks nb_transport's phases and the calls wait in the unit's
// thread: for a free queue entry and the target's END_REQ, and for a read's BEGIN_RESP.
// Debug accesses move data without time, for fast clears and instrumentation.

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "config/timing_mode.h"
#include "tlm/payload_pool.h"
#include "tlm/request_sender.h"
#include "tlm/traffic_class.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {

class MemoryPort {
 public:
  MemoryPort(const char* name, std::uint32_t outstanding, config::TimingMode mode);

  tlm_utils::simple_initiator_socket<MemoryPort> socket;

  // A read in flight, for finishRead.
  struct Ticket {
    std::uint64_t sequence = 0;
  };

  // Times are the unit's local offsets from sc_time_stamp() (zero when approximately
  // timed). Each returns when the unit may go on.
  // A read whose data the unit uses at once.
  sc_core::sc_time read(mem::TrafficClass traffic, std::uint64_t address, void* data,
                        std::uint32_t length, const sc_core::sc_time& now);
  // A read whose data the unit uses later, after finishRead; `data` must stay untouched
  // until then.
  sc_core::sc_time startRead(mem::TrafficClass traffic, std::uint64_t address, void* data,
                             std::uint32_t length, const sc_core::sc_time& now, Ticket& ticket);
  // When the data of the read has arrived.
  sc_core::sc_time finishRead(const Ticket& ticket, const sc_core::sc_time& now);
  sc_core::sc_time write(mem::TrafficClass traffic, std::uint64_t address, const void* data,
                         std::uint32_t length, const sc_core::sc_time& now);
  // The completion of every request in flight (at least now); empties the queue.
  sc_core::sc_time drain(const sc_core::sc_time& now);

  void peek(std::uint64_t address, void* data, std::uint32_t length);
  void poke(std::uint64_t address, const void* data, std::uint32_t length);

  // Records this port's transactions into `trace` where it covers their bytes; null: none.
  void traceInto(mem::TransactionTrace* trace) { trace_ = trace; }

  std::uint64_t transactions() const { return transactions_; }
  // For the waves: requests issued and not yet complete (loosely timed: completing after
  // the kernel's time), and the address of the latest.
  std::size_t requestsInFlight() const;
  std::uint64_t lastAddress() const { return last_address_; }
  // Time the unit waited for a free queue entry or the target's END_REQ, and for a
  // read's data.
  const sc_core::sc_time& queueWait() const { return queue_wait_; }
  const sc_core::sc_time& dataWait() const { return data_wait_; }
  // Restarts the counts above for a new frame (tlm/statistics.h).
  void closeFrame() {
    transactions_ = 0;
    queue_wait_ = data_wait_ = sc_core::SC_ZERO_TIME;
  }

 private:
  struct InFlight {
    std::uint64_t sequence;
    sc_core::sc_time done;                // loosely timed: absolute completion time
    ::tlm::tlm_generic_payload* payload;  // approximately timed, until its response
    std::vector<unsigned char> written;   // approximately timed: a write's own data
    sc_core::sc_time issued;              // approximately timed: for the trace
  };

  sc_core::sc_time access(bool write, mem::TrafficClass traffic, std::uint64_t address,
                          unsigned char* data, std::uint32_t length, const sc_core::sc_time& now,
                          Ticket& ticket);
  sc_core::sc_time accessLooselyTimed(bool write, mem::TrafficClass traffic, std::uint64_t address,
                                      unsigned char* data, std::uint32_t length,
                                      const sc_core::sc_time& now);
  void accessApproximatelyTimed(bool write, mem::TrafficClass traffic, std::uint64_t address,
                                unsigned char* data, std::uint32_t length);
  ::tlm::tlm_sync_enum nb_transport_bw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay);
  void responded(::tlm::tlm_generic_payload& payload);
  bool inFlight(std::uint64_t sequence) const;
  void debug(bool write, std::uint64_t address, unsigned char* data, std::uint32_t length);
  // Records the transaction in the trace when it covers the payload's bytes.
  void trace(const ::tlm::tlm_generic_payload& p, const sc_core::sc_time& issued,
             const sc_core::sc_time& completed) const;

  std::uint32_t outstanding_;
  config::TimingMode mode_;
  mem::TransactionTrace* trace_ = nullptr;
  std::deque<InFlight> in_flight_;                 // in issue order
  std::vector<std::vector<unsigned char>> spare_;  // write buffers to reuse
  mem::PayloadPool pool_;
  std::unique_ptr<mem::RequestSender> sender_;  // approximately timed
  const ::tlm::tlm_generic_payload* awaiting_end_req_ = nullptr;
  sc_core::sc_event accepted_, responded_;
  std::uint64_t next_sequence_ = 1, transactions_ = 0, last_address_ = 0;
  sc_core::sc_time queue_wait_, data_wait_;
};

}  // namespace hsvsim::modules
