#include "modules/control_port.h"

#include <string>

#include "tlm/payload_setup.h"

namespace hsvsim::modules {

ControlPort::ControlPort(const char* name, config::TimingMode mode) : socket(name), mode_(mode) {
  if (mode_ == config::TimingMode::ApproximatelyTimed) {
    socket.register_nb_transport_bw(this, &ControlPort::nb_transport_bw);
    sender_ = std::make_unique<mem::RequestSender>(
        [this](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& d) {
          return socket->nb_transport_fw(p, phase, d);
        },
        [](::tlm::tlm_generic_payload&) {},
        [this](::tlm::tlm_generic_payload& p) {
          if (&p == awaiting_) awaiting_ = nullptr;
          responded_.notify();
        });
  }
}

ControlPort::~ControlPort() {
  if (borrowing_) borrowing_->set_extension(borrowed_id_, nullptr);
}

sc_core::sc_time ControlPort::transport(const Request& request) {
  ++transactions_;
  ::tlm::tlm_generic_payload* p = pool_.acquire(mem::TrafficClass::Other);
  mem::setUpAccess(*p, request.write, request.address, static_cast<unsigned char*>(request.data),
                   request.length);
  if (request.extension) {
    p->set_extension(request.extension_id, request.extension);
    borrowing_ = p;
    borrowed_id_ = request.extension_id;
  }
  sc_core::sc_time annotation = sc_core::SC_ZERO_TIME;
  if (mode_ == config::TimingMode::LooselyTimed) {
    socket->b_transport(*p, annotation);
  } else {
    awaiting_ = p;
    sender_->send(*p);
    while (awaiting_) sc_core::wait(responded_);
  }
  std::string error;
  if (!p->is_response_ok()) {
    error = std::string(p->is_write() ? "write" : "read") + " at " +
            std::to_string(p->get_address()) + ": " + p->get_response_string();
  }
  // The extension lives on the caller's stack: off the payload before the error report
  // unwinds that stack, or the pool's destructor would free it.
  if (request.extension) p->set_extension(request.extension_id, nullptr);
  borrowing_ = nullptr;
  p->release();
  if (!error.empty()) SC_REPORT_ERROR(socket.name(), error.c_str());
  return annotation;
}

::tlm::tlm_sync_enum ControlPort::nb_transport_bw(::tlm::tlm_generic_payload& p,
                                                  ::tlm::tlm_phase& phase,
                                                  sc_core::sc_time& delay) {
  return sender_->backward(p, phase, delay);
}

}  // namespace hsvsim::modules
