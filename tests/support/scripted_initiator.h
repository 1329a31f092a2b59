#pragma once
// A TLM-2.0 initiator for tests: runs a script in its thread, with helpers to issue reads
// and writes through its socket, and records DMI invalidations.

#include <cstdint>
#include <functional>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "tlm/payload_setup.h"
#include "tlm/traffic_extension.h"

namespace hsvsim::test {

class ScriptedInitiator : public sc_core::sc_module {
 public:
  using Script = std::function<void(ScriptedInitiator&)>;
  tlm_utils::simple_initiator_socket<ScriptedInitiator> socket;

  ScriptedInitiator(const sc_core::sc_module_name& name, Script script)
      : sc_core::sc_module(name), socket("socket"), script_(std::move(script)) {
    socket.register_invalidate_direct_mem_ptr(this, &ScriptedInitiator::invalidate);
    SC_HAS_PROCESS(ScriptedInitiator);
    SC_THREAD(run);
  }

  struct Result {
    ::tlm::tlm_response_status status;
    sc_core::sc_time delay;
  };

  // One blocking transaction of `data.size()` bytes; `delay` is the local time offset
  // going in. The payload carries a traffic extension.
  Result transact(::tlm::tlm_command command, std::uint64_t address,
                  std::vector<unsigned char>& data, sc_core::sc_time delay = sc_core::SC_ZERO_TIME,
                  mem::TrafficClass traffic = mem::TrafficClass::Other) {
    ::tlm::tlm_generic_payload p;
    mem::TrafficExtension ext(traffic);
    p.set_extension(&ext);
    mem::setUpAccess(p, command == ::tlm::TLM_WRITE_COMMAND, address, data.data(),
                     static_cast<std::uint32_t>(data.size()));
    p.set_command(command);  // tests send other commands too
    customize(p);
    socket->b_transport(p, delay);
    p.clear_extension(&ext);
    return {p.get_response_status(), delay};
  }

  // One debug transaction of `data.size()` bytes; returns the bytes the target handled.
  unsigned int debugTransport(::tlm::tlm_command command, std::uint64_t address,
                              std::vector<unsigned char>& data) {
    ::tlm::tlm_generic_payload p;
    mem::setUpAccess(p, command == ::tlm::TLM_WRITE_COMMAND, address, data.data(),
                     static_cast<std::uint32_t>(data.size()));
    p.set_command(command);
    return socket->transport_dbg(p);
  }

  // Applied to the next payloads before they are sent (for refusal tests).
  std::function<void(::tlm::tlm_generic_payload&)> customize = [](::tlm::tlm_generic_payload&) {};
  std::vector<std::pair<sc_dt::uint64, sc_dt::uint64>> invalidations;

 private:
  void run() { script_(*this); }
  void invalidate(sc_dt::uint64 start, sc_dt::uint64 end) {
    invalidations.emplace_back(start, end);
  }
  Script script_;
};

}  // namespace hsvsim::test
