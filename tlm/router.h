#pragma once
// Interconnect between the units (any number of initiators) and the memory-side targets
// (caches, the DRAM), decoding addresses with a MemoryMap. Targets see the global address.
// A decode miss gets TLM_ADDRESS_ERROR_RESPONSE, a transaction crossing the end of its
// region TLM_BURST_ERROR_RESPONSE, both with a warning. DMI ranges are clipped to the
// region, and invalidations from any target reach every initiator.
//
// Approximately timed: each target's requests go out one at a time in arrival order
// (RequestSender); an initiator's END_REQ waits until its target has taken the request,
// and responses return to the initiator that sent the request. Every initiator of this
// model takes its responses at once (RequestSender), so the router never queues one.

#include <cstdint>
#include <memory>
#include <vector>

#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <systemc>
#include <tlm>

#include "tlm/memory_map.h"
#include "tlm/request_sender.h"

namespace hsvsim::mem {

class Router : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<Router> target_socket;        // from units
  tlm_utils::multi_passthrough_initiator_socket<Router> initiator_socket;  // to memory

  Router(const sc_core::sc_module_name& name, MemoryMap map);
  Router(const Router&) = delete;
  Router& operator=(const Router&) = delete;

  std::uint64_t transactions(unsigned initiator) const;
  std::uint64_t decodeErrors() const { return decode_errors_; }

 private:
  void b_transport(int id, ::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  ::tlm::tlm_sync_enum nb_transport_fw(int id, ::tlm::tlm_generic_payload& payload,
                                       ::tlm::tlm_phase& phase, sc_core::sc_time& delay);
  ::tlm::tlm_sync_enum nb_transport_bw(int id, ::tlm::tlm_generic_payload& payload,
                                       ::tlm::tlm_phase& phase, sc_core::sc_time& delay);
  // The target has taken, or answered, a request the router forwarded.
  void requestTaken(::tlm::tlm_generic_payload& payload);
  void responseArrived(::tlm::tlm_generic_payload& payload);
  unsigned int transport_dbg(int id, ::tlm::tlm_generic_payload& payload);
  bool get_direct_mem_ptr(int id, ::tlm::tlm_generic_payload& payload, ::tlm::tlm_dmi& dmi);
  void invalidate_direct_mem_ptr(int id, sc_dt::uint64 start, sc_dt::uint64 end);
  void end_of_elaboration() override;
  // The region serving the payload, or null after setting the error response.
  const MemoryRegion* decode(::tlm::tlm_generic_payload& payload);
  // The initiator of each request in flight: a few dozen at most, so a flat list.
  struct Origin {
    const ::tlm::tlm_generic_payload* payload;
    int initiator;
  };
  // The request's entry in origins_ (std::logic_error when there is none).
  std::vector<Origin>::iterator findOrigin(const ::tlm::tlm_generic_payload& payload);
  // The initiator the request came from; takeOrigin also drops the request from the list.
  int originOf(const ::tlm::tlm_generic_payload& payload) { return findOrigin(payload)->initiator; }
  int takeOrigin(const ::tlm::tlm_generic_payload& payload);

  MemoryMap map_;
  std::vector<std::unique_ptr<RequestSender>> senders_;  // per target
  std::vector<Origin> origins_;
  // The request being forwarded within an initiator's nb_transport_fw call, and what its
  // target did with it during the call.
  const ::tlm::tlm_generic_payload* forwarding_ = nullptr;
  bool taken_in_call_ = false, answered_in_call_ = false;
  std::vector<std::uint64_t> transactions_;
  std::uint64_t decode_errors_ = 0;
};

}  // namespace hsvsim::mem
