#include "tlm/response_sender.h"

namespace hsvsim::mem {

void ResponseSender::send(::tlm::tlm_generic_payload& payload) {
  waiting_.push_back(&payload);
  pump();
}

void ResponseSender::ended(::tlm::tlm_generic_payload& payload) {
  if (in_response_ != &payload) {
    SC_REPORT_ERROR("hsvsim_response_sender", "END_RESP for a transaction not in response");
    return;
  }
  in_response_ = nullptr;
  pump();
}

void ResponseSender::pump() {
  if (pumping_) return;
  pumping_ = true;
  while (!in_response_ && !waiting_.empty()) {
    ::tlm::tlm_generic_payload& p = *waiting_.front();
    waiting_.pop_front();
    in_response_ = &p;
    ::tlm::tlm_phase phase = ::tlm::BEGIN_RESP;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    const ::tlm::tlm_sync_enum status = backward_(p, phase, delay);
    if (status == ::tlm::TLM_COMPLETED ||
        (status == ::tlm::TLM_UPDATED && phase == ::tlm::END_RESP)) {
      in_response_ = nullptr;
    }
  }
  pumping_ = false;
}

bool beginsRequest(const char* target, ResponseSender& responses,
                   ::tlm::tlm_generic_payload& payload, const ::tlm::tlm_phase& phase,
                   bool request_waiting) {
  if (phase == ::tlm::END_RESP) {
    responses.ended(payload);
    return false;
  }
  if (phase != ::tlm::BEGIN_REQ || request_waiting) {
    SC_REPORT_ERROR(target, "nb_transport_fw: a phase out of the base protocol's order");
    return false;
  }
  return true;
}

}  // namespace hsvsim::mem
