#pragma once
// A target socket whose requests wait, in arrival order, for their owner's process to
// serve them, in either timing mode: the delay-stream controller and the PSV pool
// (docs/hardware.md, "Control targets"). The owner takes the oldest request (front), sets
// its response (data, status) and calls respond().
//
// Loosely timed: b_transport synchronises to the initiator's time, queues the request and
// waits in the initiator's thread until the owner responds; the response's annotation is
// handed back as the transaction's delay. Approximately timed: a BEGIN_REQ is queued at its
// time (through a payload event queue), and the response is a BEGIN_RESP, which also ends the
// request (an initiator cannot send another before it: a request that waits is back-pressure).

#include <cstdint>
#include <deque>

#include <tlm_utils/peq_with_cb_and_phase.h>
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "config/timing_mode.h"
#include "tlm/response_sender.h"

namespace hsvsim::mem {

class QueuedTarget {
 public:
  QueuedTarget(const char* name, config::TimingMode mode);

  tlm_utils::simple_target_socket<QueuedTarget> socket;

  bool empty() const { return queue_.empty(); }
  ::tlm::tlm_generic_payload& front() const { return *queue_.front().payload; }
  // Sends the oldest request's response; `annotation` (loosely timed only) is the time after
  // the initiator's at which the response is valid.
  void respond(const sc_core::sc_time& annotation = sc_core::SC_ZERO_TIME);
  // Notified (next delta) when a request joins the queue.
  const sc_core::sc_event& arrived() const { return arrived_; }

 private:
  struct Request {
    ::tlm::tlm_generic_payload* payload;
    bool* done;               // loosely timed: the waiting b_transport's flag
    sc_core::sc_time* delay;  // loosely timed: its delay, set to the annotation
  };

  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  ::tlm::tlm_sync_enum nb_transport_fw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay);
  void requestDue(::tlm::tlm_generic_payload& payload, const ::tlm::tlm_phase& phase);
  void enqueue(const Request& r);

  std::deque<Request> queue_;
  std::uint32_t in_request_ = 0;  // approximately timed: BEGIN_REQ seen, response not sent
  ResponseSender responses_;
  tlm_utils::peq_with_cb_and_phase<QueuedTarget> peq_;
  sc_core::sc_event arrived_, responded_;
};

}  // namespace hsvsim::mem
