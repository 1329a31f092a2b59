#pragma once
// A unit's initiator socket to a control target (the delay-stream controller, the PSV pool:
// tlm/queued_target.h), in either timing mode: one transaction at a time, and the unit's
// thread waits for its response. A transaction may carry an extension with what the
// generic payload cannot (the side data of a delay-stream entry); the port sets it for the
// transaction's life and takes it off again.

#include <cstdint>
#include <memory>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "config/timing_mode.h"
#include "tlm/payload_pool.h"
#include "tlm/request_sender.h"

namespace hsvsim::modules {

class ControlPort {
 public:
  ControlPort(const char* name, config::TimingMode mode);
  // A run stopped by an error leaves transactions in flight: their borrowed extensions come
  // off before the pool deletes the payloads' own.
  ~ControlPort();
  ControlPort(const ControlPort&) = delete;
  ControlPort& operator=(const ControlPort&) = delete;

  tlm_utils::simple_initiator_socket<ControlPort> socket;

  struct Request {
    bool write = false;
    std::uint64_t address = 0;
    void* data = nullptr;
    std::uint32_t length = 0;
    ::tlm::tlm_extension_base* extension = nullptr;
    unsigned int extension_id = 0;
    template <typename T>
    void attach(T& e) {
      extension = &e;
      extension_id = T::ID;
    }
  };
  // Sends the request at the kernel's time (the unit has synchronised) and returns once its
  // response has arrived, with the response's annotation (loosely timed: the time after
  // sc_time_stamp() at which it is valid; zero when approximately timed). A response that
  // is not OK is an SC_ERROR.
  sc_core::sc_time transport(const Request& request);

  std::uint64_t transactions() const { return transactions_; }

 private:
  ::tlm::tlm_sync_enum nb_transport_bw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay);

  config::TimingMode mode_;
  mem::PayloadPool pool_;
  std::unique_ptr<mem::RequestSender> sender_;  // approximately timed
  const ::tlm::tlm_generic_payload* awaiting_ = nullptr;
  ::tlm::tlm_generic_payload* borrowing_ = nullptr;  // carries the caller's extension
  unsigned int borrowed_id_ = 0;
  sc_core::sc_event responded_;
  std::uint64_t transactions_ = 0;
};

}  // namespace hsvsim::modules
