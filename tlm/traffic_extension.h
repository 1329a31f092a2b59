#pragma once
// TLM-2.0 payload extension naming a transaction's traffic class and its requester.

#include <cstdint>

#include <tlm>

#include "tlm/traffic_class.h"

namespace hsvsim::mem {

class TrafficExtension : public ::tlm::tlm_extension<TrafficExtension> {
 public:
  TrafficExtension() = default;
  explicit TrafficExtension(TrafficClass traffic) : traffic_class(traffic) {}

  ::tlm::tlm_extension_base* clone() const override { return new TrafficExtension(*this); }
  void copy_from(const ::tlm::tlm_extension_base& other) override {
    *this = static_cast<const TrafficExtension&>(other);
  }

  TrafficClass traffic_class = TrafficClass::Other;
  // For the transaction trace (tlm/transaction_trace.h): who sent it (its payload pool's
  // owner), and whether a cache served it and missed on one of its lines.
  const char* requester = "";
  bool through_cache = false, missed = false;
};

// The class of a payload: its extension's, or Other without one.
inline TrafficClass trafficClassOf(const ::tlm::tlm_generic_payload& p) {
  const TrafficExtension* e = p.get_extension<TrafficExtension>();
  return e ? e->traffic_class : TrafficClass::Other;
}

}  // namespace hsvsim::mem
