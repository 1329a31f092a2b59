#include "tlm/queued_target.h"

namespace hsvsim::mem {

QueuedTarget::QueuedTarget(const char* name, config::TimingMode mode)
    : socket(name),
      responses_(
          [this](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& delay) {
            return socket->nb_transport_bw(p, phase, delay);
          }),
      peq_((std::string(name) + "_peq").c_str(), this, &QueuedTarget::requestDue),
      arrived_((std::string(name) + "_arrived").c_str()),
      responded_((std::string(name) + "_responded").c_str()) {
  if (mode == config::TimingMode::ApproximatelyTimed) {
    socket.register_nb_transport_fw(this, &QueuedTarget::nb_transport_fw);
  } else {
    socket.register_b_transport(this, &QueuedTarget::b_transport);
  }
}

void QueuedTarget::enqueue(const Request& r) {
  queue_.push_back(r);
  arrived_.notify(sc_core::SC_ZERO_TIME);
}

void QueuedTarget::b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
  // The owner serves the request at the initiator's time.
  if (delay != sc_core::SC_ZERO_TIME) {
    sc_core::wait(delay);
    delay = sc_core::SC_ZERO_TIME;
  }
  bool done = false;
  enqueue({&payload, &done, &delay});
  while (!done) sc_core::wait(responded_);
}

::tlm::tlm_sync_enum QueuedTarget::nb_transport_fw(::tlm::tlm_generic_payload& payload,
                                                   ::tlm::tlm_phase& phase,
                                                   sc_core::sc_time& delay) {
  if (!beginsRequest(socket.name(), responses_, payload, phase, in_request_ > 0)) {
    return ::tlm::TLM_COMPLETED;
  }
  ++in_request_;
  peq_.notify(payload, phase, delay);
  return ::tlm::TLM_ACCEPTED;
}

void QueuedTarget::requestDue(::tlm::tlm_generic_payload& payload, const ::tlm::tlm_phase&) {
  enqueue({&payload, nullptr, nullptr});
}

void QueuedTarget::respond(const sc_core::sc_time& annotation) {
  if (queue_.empty()) SC_REPORT_FATAL(socket.name(), "respond() with no request waiting");
  const Request r = queue_.front();
  queue_.pop_front();
  if (r.done) {
    *r.delay = annotation;
    *r.done = true;
    responded_.notify();
    return;
  }
  --in_request_;
  responses_.send(*r.payload);
}

}  // namespace hsvsim::mem
