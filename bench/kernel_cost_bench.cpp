// What the SystemC kernel charges for the steps an approximately-timed transaction is made
// of (docs/performance.md, "The two timing modes"): the floor under the AT mode's wall time,
// whatever the model does in its callbacks. One primitive per process (one elaboration):
//
//   kernel_cost_bench timed-method|delta-method|timed-thread|event-thread|peq [STEPS]
//
// timed-method: a method re-notifying itself a clock later (a DRAM scheduler's wake-up);
// delta-method: the same at zero time (a delta cycle); timed-thread: a thread waiting a
// clock (a unit's synchronisation); event-thread: a method waking a waiting thread by an
// immediate notification, a clock apart (a response reaching a unit); peq: a payload event
// queue delivering a payload a clock later (a cache's or the DRAM's response).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <tlm_utils/peq_with_cb_and_phase.h>
#include <systemc>
#include <tlm>

namespace {

const sc_core::sc_time kClock(2427, sc_core::SC_PS);  // a core clock at 412 MHz

class KernelCost : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(KernelCost);
  KernelCost(const sc_core::sc_module_name& name, const std::string& primitive, long steps)
      : sc_core::sc_module(name), steps_(steps), peq_(this, &KernelCost::delivered) {
    if (primitive == "timed-method") {
      SC_METHOD(timedMethod);
      sensitive << tick_;
    } else if (primitive == "delta-method") {
      SC_METHOD(deltaMethod);
      sensitive << tick_;
    } else if (primitive == "timed-thread") {
      SC_THREAD(timedThread);
    } else if (primitive == "event-thread") {
      SC_METHOD(notifier);
      sensitive << tick_;
      SC_THREAD(waiter);
    } else if (primitive == "peq") {
      SC_METHOD(startQueue);
    } else {
      valid_ = false;
    }
  }
  bool valid() const { return valid_; }

 private:
  bool more() { return ++done_ < steps_; }
  void timedMethod() {
    if (more()) tick_.notify(kClock);
  }
  void deltaMethod() {
    if (more()) tick_.notify(sc_core::SC_ZERO_TIME);
  }
  void timedThread() {
    while (more()) wait(kClock);
  }
  void notifier() {
    woken_.notify();
    if (more()) tick_.notify(kClock);
  }
  void waiter() {
    for (;;) wait(woken_);
  }
  void startQueue() { deliverLater(payload_); }
  void deliverLater(tlm::tlm_generic_payload& p) {
    tlm::tlm_phase phase = tlm::BEGIN_RESP;
    peq_.notify(p, phase, kClock);
  }
  void delivered(tlm::tlm_generic_payload& p, const tlm::tlm_phase&) {
    if (more()) deliverLater(p);
  }

  long steps_, done_ = 0;
  bool valid_ = true;
  sc_core::sc_event tick_, woken_;
  tlm::tlm_generic_payload payload_;
  tlm_utils::peq_with_cb_and_phase<KernelCost> peq_;
};

}  // namespace

int sc_main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s timed-method|delta-method|timed-thread|event-thread|peq [STEPS]\n",
                 argv[0]);
    return 2;
  }
  const long steps = argc > 2 ? std::atol(argv[2]) : 2000000;
  if (steps <= 0) {
    std::fprintf(stderr, "STEPS must be a positive number\n");
    return 2;
  }
  KernelCost bench("bench", argv[1], steps);
  if (!bench.valid()) {
    std::fprintf(stderr, "unknown primitive %s\n", argv[1]);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  sc_core::sc_start();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %.1f ns per step (%ld steps, %llu delta cycles)\n", argv[1],
              s * 1e9 / static_cast<double>(steps), steps,
              static_cast<unsigned long long>(sc_core::sc_delta_count()));
  return 0;
}
