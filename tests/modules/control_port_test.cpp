// The control port leaves the extension a caller attached to a transaction alone: a run that
// stops with a transaction still in flight (an SC_ERROR in another unit, found by `hsvsim
// verify --inject dram-loses-write`: Stage 2 of one pipeline stopped the run while Stage 1
// of another waited on the delay stream) must not have the port's payload pool delete the
// caller's extension when the pipeline is destroyed. Before the fix it did, and the run
// ended in a segmentation fault instead of "the model stopped".

#include <memory>

#include <gtest/gtest.h>
#include <tlm_utils/simple_target_socket.h>

#include "modules/control_port.h"

namespace hsvsim::modules {
namespace {

struct CountedExtension : ::tlm::tlm_extension<CountedExtension> {
  explicit CountedExtension(int& deleted) : deleted_(deleted) {}
  ~CountedExtension() override { ++deleted_; }
  ::tlm::tlm_extension_base* clone() const override { return new CountedExtension(deleted_); }
  void copy_from(const ::tlm::tlm_extension_base&) override {}
  int& deleted_;
};

// A target that never answers.
class SilentTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<SilentTarget> socket;
  explicit SilentTarget(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {
    socket.register_b_transport(this, &SilentTarget::b_transport);
  }

 private:
  void b_transport(::tlm::tlm_generic_payload&, sc_core::sc_time&) { sc_core::wait(never_); }
  sc_core::sc_event never_;
};

class Caller : public sc_core::sc_module {
 public:
  ControlPort port;
  CountedExtension* extension = nullptr;
  bool sent = false;

  Caller(const sc_core::sc_module_name& name, CountedExtension& e)
      : sc_core::sc_module(name), port("port", config::TimingMode::LooselyTimed), extension(&e) {
    SC_HAS_PROCESS(Caller);
    SC_THREAD(run);
  }

 private:
  void run() {
    std::uint32_t word = 0;
    ControlPort::Request r{false, 0, &word, sizeof word};
    r.attach(*extension);
    sent = true;
    port.transport(r);
  }
};

TEST(ControlPort, DestroyedWithATransactionInFlightLeavesTheCallersExtensionAlone) {
  int deleted = 0;
  auto extension = std::make_unique<CountedExtension>(deleted);
  {
    SilentTarget target("target");
    Caller caller("caller", *extension);
    caller.port.socket.bind(target.socket);
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
    ASSERT_TRUE(caller.sent);
  }
  EXPECT_EQ(deleted, 0) << "the port's pool deleted an extension it does not own";
  extension.reset();
  EXPECT_EQ(deleted, 1);
}

}  // namespace
}  // namespace hsvsim::modules
