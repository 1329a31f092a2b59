#include "tlm/request_sender.h"

namespace hsvsim::mem {

RequestSender::RequestSender(Forward forward, Notify accepted, Notify responded)
    : forward_(std::move(forward)),
      accepted_(std::move(accepted)),
      responded_(std::move(responded)) {}

void RequestSender::send(::tlm::tlm_generic_payload& payload) {
  waiting_.push_back(&payload);
  pump();
}

void RequestSender::requestEnded(::tlm::tlm_generic_payload& payload) {
  if (in_request_ == &payload) in_request_ = nullptr;
  accepted_(payload);
}

void RequestSender::pump() {
  // Accepting or responding may send more; the outermost call sends them.
  if (pumping_) return;
  pumping_ = true;
  while (!in_request_ && !waiting_.empty()) {
    ::tlm::tlm_generic_payload& p = *waiting_.front();
    waiting_.pop_front();
    in_request_ = &p;
    ::tlm::tlm_phase phase = ::tlm::BEGIN_REQ;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    const ::tlm::tlm_sync_enum status = forward_(p, phase, delay);
    if (status == ::tlm::TLM_COMPLETED) {
      requestEnded(p);
      responded_(p);
    } else if (status == ::tlm::TLM_UPDATED && phase == ::tlm::END_REQ) {
      requestEnded(p);
    } else if (status == ::tlm::TLM_UPDATED && phase == ::tlm::BEGIN_RESP) {
      requestEnded(p);
      // END_RESP goes back on the forward path before the payload is handed on (and
      // perhaps released).
      ::tlm::tlm_phase end = ::tlm::END_RESP;
      sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
      forward_(p, end, zero);
      responded_(p);
    }
  }
  pumping_ = false;
}

::tlm::tlm_sync_enum RequestSender::backward(::tlm::tlm_generic_payload& payload,
                                             ::tlm::tlm_phase& phase, sc_core::sc_time&) {
  if (phase == ::tlm::END_REQ) {
    requestEnded(payload);
    pump();
    return ::tlm::TLM_ACCEPTED;
  }
  if (phase == ::tlm::BEGIN_RESP) {
    if (in_request_ == &payload) requestEnded(payload);  // END_REQ implied
    responded_(payload);
    pump();
    return ::tlm::TLM_COMPLETED;
  }
  SC_REPORT_ERROR("hsvsim_request_sender", "unexpected phase on the backward path");
  return ::tlm::TLM_COMPLETED;
}

}  // namespace hsvsim::mem
