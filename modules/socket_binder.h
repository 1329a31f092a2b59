#pragma once
// Binds initiator sockets to target sockets, with the TLM-2.0 base-protocol checker
// (third_party/tlm2_base_protocol_checker) in line on every binding when checking is on
// (pipeline.protocol_checks): every phase sequence, exclusion rule, timing annotation and
// payload attribute crossing the binding is checked, in both timing modes, and a violation
// is an SC_ERROR.

#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

namespace hsvsim::modules {

class SocketBinder {
 public:
  explicit SocketBinder(bool check) : check_(check) {}

  template <typename Initiator, typename Target>
  void bind(Initiator& initiator, Target& target) {
    if (!check_) {
      initiator.bind(target);
      return;
    }
    const Checker c = addChecker(std::string(initiator.basename()) + "_checker");
    initiator.bind(c.target);
    c.initiator.bind(target);
  }

 private:
  struct Checker {
    ::tlm::tlm_target_socket<32>& target;
    ::tlm::tlm_initiator_socket<32>& initiator;
  };
  Checker addChecker(const std::string& name);

  bool check_;
  std::vector<std::unique_ptr<sc_core::sc_module>> modules_;
};

}  // namespace hsvsim::modules
