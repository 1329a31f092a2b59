#include "tlm/router.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tlm/payload_checks.h"

namespace hsvsim::mem {

Router::Router(const sc_core::sc_module_name& name, MemoryMap map)
    : sc_core::sc_module(name),
      target_socket("target_socket"),
      initiator_socket("initiator_socket"),
      map_(std::move(map)) {
  target_socket.register_b_transport(this, &Router::b_transport);
  target_socket.register_nb_transport_fw(this, &Router::nb_transport_fw);
  initiator_socket.register_nb_transport_bw(this, &Router::nb_transport_bw);
  target_socket.register_transport_dbg(this, &Router::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &Router::get_direct_mem_ptr);
  initiator_socket.register_invalidate_direct_mem_ptr(this, &Router::invalidate_direct_mem_ptr);
}

void Router::end_of_elaboration() {
  transactions_.assign(static_cast<std::size_t>(target_socket.size()), 0);
  for (int t = 0; t < static_cast<int>(initiator_socket.size()); ++t) {
    senders_.push_back(std::make_unique<RequestSender>(
        [this, t](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& d) {
          return initiator_socket[t]->nb_transport_fw(p, phase, d);
        },
        [this](::tlm::tlm_generic_payload& p) { requestTaken(p); },
        [this](::tlm::tlm_generic_payload& p) { responseArrived(p); }));
  }
  for (const MemoryRegion& r : map_.regions()) {
    if (r.target >= static_cast<unsigned>(initiator_socket.size())) {
      SC_REPORT_ERROR(name(), ("memory_map." + r.name + ": target " + std::to_string(r.target) +
                               " is not bound")
                                  .c_str());
    }
  }
}

std::uint64_t Router::transactions(unsigned initiator) const {
  return initiator < transactions_.size() ? transactions_[initiator] : 0;
}

const MemoryRegion* Router::decode(::tlm::tlm_generic_payload& p) {
  const MemoryRegion* region = map_.find(p.get_address());
  if (!region) {
    ++decode_errors_;
    refuse(name(), p, {::tlm::TLM_ADDRESS_ERROR_RESPONSE, "address in no region"});
    return nullptr;
  }
  if (p.get_data_length() > region->end() - p.get_address()) {
    ++decode_errors_;
    refuse(name(), p,
           {::tlm::TLM_BURST_ERROR_RESPONSE, "transaction crossing the end of its region"});
    return nullptr;
  }
  return region;
}

void Router::b_transport(int id, ::tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  ++transactions_[static_cast<std::size_t>(id)];
  const MemoryRegion* region = decode(p);
  if (!region) return;
  initiator_socket[static_cast<int>(region->target)]->b_transport(p, delay);
}

::tlm::tlm_sync_enum Router::nb_transport_fw(int id, ::tlm::tlm_generic_payload& p,
                                             ::tlm::tlm_phase& phase, sc_core::sc_time&) {
  if (phase != ::tlm::BEGIN_REQ) {
    // Responses are ended at once on the target side (RequestSender): no END_RESP is due.
    SC_REPORT_ERROR(name(), "nb_transport_fw: only BEGIN_REQ is expected");
    return ::tlm::TLM_COMPLETED;
  }
  ++transactions_[static_cast<std::size_t>(id)];
  const MemoryRegion* region = decode(p);
  if (!region) return ::tlm::TLM_COMPLETED;  // early completion with the error response
  origins_.push_back({&p, id});
  forwarding_ = &p;
  taken_in_call_ = answered_in_call_ = false;
  senders_[region->target]->send(p);
  forwarding_ = nullptr;
  if (answered_in_call_) {
    takeOrigin(p);
    return ::tlm::TLM_COMPLETED;
  }
  if (taken_in_call_) {
    phase = ::tlm::END_REQ;
    return ::tlm::TLM_UPDATED;
  }
  return ::tlm::TLM_ACCEPTED;
}

::tlm::tlm_sync_enum Router::nb_transport_bw(int id, ::tlm::tlm_generic_payload& p,
                                             ::tlm::tlm_phase& phase, sc_core::sc_time& delay) {
  return senders_[static_cast<std::size_t>(id)]->backward(p, phase, delay);
}

std::vector<Router::Origin>::iterator Router::findOrigin(const ::tlm::tlm_generic_payload& p) {
  const auto it = std::find_if(origins_.begin(), origins_.end(),
                               [&](const Origin& o) { return o.payload == &p; });
  if (it == origins_.end()) {
    throw std::logic_error(std::string(name()) +
                           ": a transaction the router did not forward came back");
  }
  return it;
}

int Router::takeOrigin(const ::tlm::tlm_generic_payload& p) {
  const auto it = findOrigin(p);
  const int id = it->initiator;
  *it = origins_.back();
  origins_.pop_back();
  return id;
}

void Router::requestTaken(::tlm::tlm_generic_payload& p) {
  if (&p == forwarding_) {
    taken_in_call_ = true;
    return;
  }
  ::tlm::tlm_phase phase = ::tlm::END_REQ;
  sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
  target_socket[originOf(p)]->nb_transport_bw(p, phase, zero);
}

void Router::responseArrived(::tlm::tlm_generic_payload& p) {
  if (&p == forwarding_) {
    answered_in_call_ = true;
    return;
  }
  const int id = takeOrigin(p);
  ::tlm::tlm_phase phase = ::tlm::BEGIN_RESP;
  sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
  if (target_socket[id]->nb_transport_bw(p, phase, zero) != ::tlm::TLM_COMPLETED) {
    SC_REPORT_ERROR(name(), "an initiator did not take its response at once");
  }
}

unsigned int Router::transport_dbg(int, ::tlm::tlm_generic_payload& p) {
  const MemoryRegion* region = decode(p);
  if (!region) return 0;
  return initiator_socket[static_cast<int>(region->target)]->transport_dbg(p);
}

bool Router::get_direct_mem_ptr(int, ::tlm::tlm_generic_payload& p, ::tlm::tlm_dmi& dmi) {
  const MemoryRegion* region = map_.find(p.get_address());
  if (!region) return false;
  const bool granted =
      initiator_socket[static_cast<int>(region->target)]->get_direct_mem_ptr(p, dmi);
  // The grant may not reach beyond the region: clip it, moving the pointer along.
  if (dmi.get_start_address() < region->base) {
    dmi.set_dmi_ptr(dmi.get_dmi_ptr() + (region->base - dmi.get_start_address()));
    dmi.set_start_address(region->base);
  }
  dmi.set_end_address(std::min<sc_dt::uint64>(dmi.get_end_address(), region->end() - 1));
  return granted;
}

void Router::invalidate_direct_mem_ptr(int, sc_dt::uint64 start, sc_dt::uint64 end) {
  for (int i = 0; i < static_cast<int>(target_socket.size()); ++i) {
    target_socket[i]->invalidate_direct_mem_ptr(start, end);
  }
}

}  // namespace hsvsim::mem
