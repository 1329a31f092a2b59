#pragma once
// An approximately-timed TLM-2.0 initiator for tests: its script sends BEGIN_REQs (waiting
// for each END_REQ, as the base protocol's request exclusion rule asks), and every phase
// of every transaction is recorded with its simulated time, so that tests can assert exact
// phase sequences, back-pressure and completion orders.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "tlm/payload_pool.h"
#include "tlm/payload_setup.h"

namespace hsvsim::test {

class PhaseRecorder : public sc_core::sc_module {
 public:
  using Script = std::function<void(PhaseRecorder&)>;
  tlm_utils::simple_initiator_socket<PhaseRecorder> socket;

  struct Event {
    int transaction;  // in the order sent, from 0
    std::string phase;
    sc_core::sc_time time;
  };
  std::vector<Event> events;

  PhaseRecorder(const sc_core::sc_module_name& name, Script script)
      : sc_core::sc_module(name), socket("socket"), script_(std::move(script)) {
    socket.register_nb_transport_bw(this, &PhaseRecorder::nb_transport_bw);
    SC_HAS_PROCESS(PhaseRecorder);
    SC_THREAD(run);
  }

  // Sends BEGIN_REQ now and returns once the target has ended the request.
  void send(bool write, std::uint64_t address, std::uint32_t length) {
    data_.emplace_back(length, static_cast<unsigned char>(0x5a));
    ::tlm::tlm_generic_payload* p = pool_.acquire(mem::TrafficClass::Other);
    mem::setUpAccess(*p, write, address, data_.back().data(), length);
    const int id = static_cast<int>(sent_.size());
    sent_.push_back(p);
    record(id, "BEGIN_REQ");
    ::tlm::tlm_phase phase = ::tlm::BEGIN_REQ;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    const ::tlm::tlm_sync_enum status = socket->nb_transport_fw(*p, phase, delay);
    if (status == ::tlm::TLM_UPDATED && phase == ::tlm::END_REQ) {
      record(id, "END_REQ");
    } else if (status == ::tlm::TLM_COMPLETED) {
      record(id, "COMPLETED");
    }
    while (!ended(id)) sc_core::wait(changed_);
  }
  void waitForResponses() {
    while (responses_ < sent_.size()) sc_core::wait(changed_);
  }
  // The time of a transaction's phase, or SC_ZERO_TIME with a test failure when absent.
  sc_core::sc_time timeOf(int transaction, const std::string& phase) const {
    for (const Event& e : events) {
      if (e.transaction == transaction && e.phase == phase) return e.time;
    }
    ADD_FAILURE() << "transaction " << transaction << " has no " << phase;
    return sc_core::SC_ZERO_TIME;
  }
  // The transactions in the order their responses began.
  std::vector<int> responseOrder() const {
    std::vector<int> order;
    for (const Event& e : events) {
      if (e.phase == "BEGIN_RESP") order.push_back(e.transaction);
    }
    return order;
  }
  const ::tlm::tlm_generic_payload& payload(int transaction) const { return *sent_[transaction]; }

 private:
  void run() { script_(*this); }
  int idOf(const ::tlm::tlm_generic_payload& p) const {
    for (std::size_t i = 0; i < sent_.size(); ++i) {
      if (sent_[i] == &p) return static_cast<int>(i);
    }
    return -1;
  }
  bool ended(int id) const {
    for (const Event& e : events) {
      if (e.transaction == id && e.phase != "BEGIN_REQ") return true;
    }
    return false;
  }
  void record(int id, const char* phase) {
    events.push_back({id, phase, sc_core::sc_time_stamp()});
    changed_.notify(sc_core::SC_ZERO_TIME);
  }
  ::tlm::tlm_sync_enum nb_transport_bw(::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time&) {
    const int id = idOf(p);
    if (phase == ::tlm::END_REQ) {
      record(id, "END_REQ");
      return ::tlm::TLM_ACCEPTED;
    }
    record(id, "BEGIN_RESP");
    ++responses_;
    return ::tlm::TLM_COMPLETED;
  }

  Script script_;
  mem::PayloadPool pool_;
  std::vector<::tlm::tlm_generic_payload*> sent_;  // held for the test's checks
  std::vector<std::vector<unsigned char>> data_;
  std::size_t responses_ = 0;
  sc_core::sc_event changed_;
};

}  // namespace hsvsim::test
