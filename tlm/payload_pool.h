#pragma once
// A memory manager that recycles generic payloads (and their traffic extension), so that
// issuing a transaction allocates nothing once the pool has warmed up.

#include <string>
#include <vector>

#include <tlm>

#include "tlm/traffic_extension.h"

namespace hsvsim::mem {

class PayloadPool : public ::tlm::tlm_mm_interface {
 public:
  // owner: the requester its payloads name (the initiator's name), for traces.
  explicit PayloadPool(std::string owner = {}) : owner_(std::move(owner)) {}
  PayloadPool(const PayloadPool&) = delete;
  PayloadPool& operator=(const PayloadPool&) = delete;
  ~PayloadPool() override;

  // A payload with reference count 1 and a traffic extension set to `traffic`.
  ::tlm::tlm_generic_payload* acquire(TrafficClass traffic);
  void free(::tlm::tlm_generic_payload* payload) override;

  std::size_t allocated() const { return all_.size(); }
  std::size_t available() const { return free_.size(); }

 private:
  std::string owner_;
  std::vector<::tlm::tlm_generic_payload*> all_, free_;
};

}  // namespace hsvsim::mem
