#pragma once
// The initiator side of the base protocol's request phase on one socket (approximately
// timed): BEGIN_REQ one transaction at a time, the next once the target has ended the
// request (the request exclusion rule), and every response accepted at once (BEGIN_RESP
// answered with TLM_COMPLETED, so that no response ever waits on this side). Early
// completion, and END_REQ skipped by a BEGIN_RESP, are handled. Transactions are sent with
// no timing annotation: a sender sends at the time it means.

#include <cstddef>
#include <deque>
#include <functional>

#include <systemc>
#include <tlm>

namespace hsvsim::mem {

class RequestSender {
 public:
  using Forward = std::function<::tlm::tlm_sync_enum(::tlm::tlm_generic_payload&, ::tlm::tlm_phase&,
                                                     sc_core::sc_time&)>;
  using Notify = std::function<void(::tlm::tlm_generic_payload&)>;

  // forward: the socket's nb_transport_fw. accepted: the target has taken the request
  // (END_REQ). responded: its response has arrived (data valid, status set).
  RequestSender(Forward forward, Notify accepted, Notify responded);

  // Sends BEGIN_REQ now, or once the requests queued before it have been accepted.
  void send(::tlm::tlm_generic_payload& payload);
  // The socket's nb_transport_bw.
  ::tlm::tlm_sync_enum backward(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                sc_core::sc_time& delay);

  bool idle() const { return !in_request_ && waiting_.empty(); }
  std::size_t waiting() const { return waiting_.size() + (in_request_ ? 1 : 0); }

 private:
  // Sends queued requests while the target takes them at once.
  void pump();
  void requestEnded(::tlm::tlm_generic_payload& payload);

  Forward forward_;
  Notify accepted_, responded_;
  std::deque<::tlm::tlm_generic_payload*> waiting_;
  ::tlm::tlm_generic_payload* in_request_ = nullptr;  // sent, END_REQ not yet seen
  bool pumping_ = false;
};

}  // namespace hsvsim::mem
