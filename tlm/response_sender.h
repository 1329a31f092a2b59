#pragma once
// The target side of the base protocol's response phase on one socket (approximately
// timed): BEGIN_RESP one transaction at a time, the next once the initiator has ended the
// response (the response exclusion rule), by its return value or by END_RESP on the
// forward path.

#include <deque>
#include <functional>

#include <systemc>
#include <tlm>

namespace hsvsim::mem {

class ResponseSender {
 public:
  using Backward = std::function<::tlm::tlm_sync_enum(::tlm::tlm_generic_payload&,
                                                      ::tlm::tlm_phase&, sc_core::sc_time&)>;

  explicit ResponseSender(Backward backward) : backward_(std::move(backward)) {}

  // Sends BEGIN_RESP now, or after the responses queued before it.
  void send(::tlm::tlm_generic_payload& payload);
  // END_RESP arrived on the forward path.
  void ended(::tlm::tlm_generic_payload& payload);

  bool idle() const { return !in_response_ && waiting_.empty(); }

 private:
  void pump();

  Backward backward_;
  std::deque<::tlm::tlm_generic_payload*> waiting_;
  ::tlm::tlm_generic_payload* in_response_ = nullptr;
  bool pumping_ = false;
};

// The start of a target's nb_transport_fw: END_RESP ends the response in progress on
// `responses`; a BEGIN_REQ while the target still holds one whose END_REQ waits
// (`request_waiting`), or any other phase, is an error reported as `target`. True when the
// call is a BEGIN_REQ the target must take; otherwise it returns TLM_COMPLETED.
bool beginsRequest(const char* target, ResponseSender& responses,
                   ::tlm::tlm_generic_payload& payload, const ::tlm::tlm_phase& phase,
                   bool request_waiting);

}  // namespace hsvsim::mem
