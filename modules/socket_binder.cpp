#include "modules/socket_binder.h"

#include <limits>

// A system include (modules/CMakeLists.txt): the vendored header is not held to our warnings.
#include <tlm2_base_protocol_checker.h>

namespace hsvsim::modules {

SocketBinder::Checker SocketBinder::addChecker(const std::string& name) {
  using ProtocolChecker = tlm_utils::tlm2_base_protocol_checker<32>;
  // The checker stops after a global number of checks by default; a test run checks all.
  if (modules_.empty()) ProtocolChecker::set_num_checks(std::numeric_limits<sc_dt::uint64>::max());
  auto checker = std::make_unique<ProtocolChecker>(sc_core::sc_gen_unique_name(name.c_str()));
  Checker sockets{checker->target_socket, checker->initiator_socket};
  modules_.push_back(std::move(checker));
  return sockets;
}

}  // namespace hsvsim::modules
