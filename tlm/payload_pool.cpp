#include "tlm/payload_pool.h"

namespace hsvsim::mem {

PayloadPool::~PayloadPool() {
  for (::tlm::tlm_generic_payload* p : all_) {
    // The extension belongs to the payload; free_all_extensions deletes it.
    p->free_all_extensions();
    delete p;
  }
}

::tlm::tlm_generic_payload* PayloadPool::acquire(TrafficClass traffic) {
  ::tlm::tlm_generic_payload* p;
  if (free_.empty()) {
    p = new ::tlm::tlm_generic_payload(this);
    p->set_extension(new TrafficExtension);
    all_.push_back(p);
  } else {
    p = free_.back();
    free_.pop_back();
  }
  TrafficExtension* e = p->get_extension<TrafficExtension>();
  e->traffic_class = traffic;
  e->requester = owner_.c_str();
  e->through_cache = e->missed = false;
  p->set_response_status(::tlm::TLM_INCOMPLETE_RESPONSE);
  p->set_byte_enable_ptr(nullptr);
  p->set_byte_enable_length(0);
  p->set_streaming_width(0);
  p->set_dmi_allowed(false);
  p->acquire();
  return p;
}

void PayloadPool::free(::tlm::tlm_generic_payload* payload) {
  // Keep the extension for the next user; reset() would delete only auto extensions.
  free_.push_back(payload);
}

}  // namespace hsvsim::mem
