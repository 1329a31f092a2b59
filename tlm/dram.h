#pragma once
// The DRAM as a TLM-2.0 target. Loosely timed: b_transport with the annotated delay of
// DramTimingModel, in arrival order; under the fr-fcfs scheduler writes are acknowledged at
// once and served in drains (dram_write_queue.h). Approximately timed: nb_transport through the
// controller of dram_controller.h: a request is taken (END_REQ) when its channels' queues
// have room, else END_REQ waits (back-pressure); its data moves when it is taken, so that
// every access sees the ones taken before it whatever order the scheduler serves them in
// (a controller's write-to-read forwarding); BEGIN_RESP comes when its last data beat ends.
// Both: transport_dbg without time, and DMI into the sparse backing store with read and
// write latencies. Unsupported requests get the proper TLM error response and a warning
// (SC_REPORT_WARNING with the module's name as message type).

#include <array>
#include <cstdint>

#include <memory>
#include <optional>

#include <tlm_utils/peq_with_cb_and_phase.h>
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include "config/dram_config.h"
#include "config/timing_mode.h"
#include "tlm/dram_controller.h"
#include "tlm/dram_timing_model.h"
#include "tlm/dram_write_queue.h"
#include "tlm/fault.h"
#include "tlm/response_sender.h"
#include "tlm/sparse_memory.h"
#include "tlm/statistics.h"
#include "tlm/traffic_class.h"
#include "tlm/traffic_statistics.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::mem {

// The DRAM's deliberate bug (tlm/fault.h).
inline constexpr FaultInfo kDramLosesWrite{
    "dram-loses-write", 16,
    "the DRAM acknowledges a write without storing it: later reads return the stale line"};

class Dram : public sc_core::sc_module, public StatisticsSource {
 public:
  tlm_utils::simple_target_socket<Dram> target_socket;

  // `fault`: the armed fault of the run (tlm/fault.h); the DRAM's is kDramLosesWrite (above).
  Dram(const sc_core::sc_module_name& name, const config::DramConfig& config,
       config::TimingMode mode = config::TimingMode::LooselyTimed, ArmedFault fault = nullptr);
  Dram(const Dram&) = delete;
  Dram& operator=(const Dram&) = delete;

  // The simulated time of a cycle count of the command clock, as the target annotates it.
  sc_core::sc_time cyclesToTime(std::uint64_t cycles) const;
  // The first command-clock cycle at or after t.
  std::uint64_t cycleAt(const sc_core::sc_time& t) const;

  // Serves the writes the loosely-timed DRAM still queues (none otherwise), none before
  // `at`; returns when the last one's data ends (`at` when none was queued). A frame's end
  // calls it, so that its statistics and time hold all of its writes.
  sc_core::sc_time drainWrites(const sc_core::sc_time& at);

  // Drops every page of the backing store and invalidates all DMI pointers granted.
  void releaseMemory();

  const DramTimingModel& timing() const { return timing_; }
  const SparseMemory& memory() const { return memory_; }
  std::uint64_t bytesRead(TrafficClass c) const { return bytes_read_[static_cast<std::size_t>(c)]; }
  std::uint64_t bytesWritten(TrafficClass c) const {
    return bytes_written_[static_cast<std::size_t>(c)];
  }
  const TrafficBytes& bytesRead() const { return bytes_read_; }
  const TrafficBytes& bytesWritten() const { return bytes_written_; }
  // The counts above are the frame's (tlm/statistics.h); these are the run's so far.
  std::uint64_t runBytesRead(TrafficClass c) const {
    return bytesRead(c) + earlier_read_[static_cast<std::size_t>(c)];
  }
  std::uint64_t runBytesWritten(TrafficClass c) const {
    return bytesWritten(c) + earlier_written_[static_cast<std::size_t>(c)];
  }
  std::uint64_t refusals() const { return refusals_; }
  // Records the requests into `trace` where it covers their bytes; null: none.
  void traceInto(TransactionTrace* trace) { trace_ = trace; }
  // The approximately-timed controller (null when loosely timed).
  const DramController* controller() const { return controller_.get(); }

  // Bytes per traffic class and in all, row hits / misses / conflicts, refreshes, data-bus
  // busy time, the requests' time in the DRAM and the peak bandwidth.
  std::vector<Statistic> statistics() const override;
  void closeFrame() override;

 private:
  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  ::tlm::tlm_sync_enum nb_transport_fw(::tlm::tlm_generic_payload& payload, ::tlm::tlm_phase& phase,
                                       sc_core::sc_time& delay);
  // Queues a request the controller has room for, moving its data.
  void take(::tlm::tlm_generic_payload& payload, std::uint64_t arrival);
  // The controller's decisions at the current time, then the next wake-up.
  void schedule();
  void respond(::tlm::tlm_generic_payload& payload, const ::tlm::tlm_phase& phase);
  void count(const ::tlm::tlm_generic_payload& payload);
  unsigned int transport_dbg(::tlm::tlm_generic_payload& payload);
  bool get_direct_mem_ptr(::tlm::tlm_generic_payload& payload, ::tlm::tlm_dmi& dmi);
  // Sets the error response and reports it when the target cannot serve the payload.
  bool accept(::tlm::tlm_generic_payload& payload);
  void copyData(::tlm::tlm_generic_payload& payload);
  // Records the request in the transaction trace when it covers its bytes; `done` is known
  // loosely timed only.
  void traceRequest(const ::tlm::tlm_generic_payload& payload, const sc_core::sc_time& arrival,
                    const std::optional<sc_core::sc_time>& done) const;

  config::DramConfig config_;
  DramTimingModel timing_;
  SparseMemory memory_;
  FaultTrigger lost_write_;
  TransactionTrace* trace_ = nullptr;
  TrafficBytes bytes_read_{}, bytes_written_{};      // this frame
  TrafficBytes earlier_read_{}, earlier_written_{};  // the frames before it
  std::uint64_t refusals_ = 0;
  // Loosely timed under fr-fcfs only.
  std::unique_ptr<DramWriteQueue> write_queue_;
  // Approximately timed only.
  std::unique_ptr<DramController> controller_;
  ::tlm::tlm_generic_payload* waiting_ = nullptr;  // BEGIN_REQ without room yet
  std::uint64_t waiting_arrival_ = 0;
  sc_core::sc_event decide_;
  tlm_utils::peq_with_cb_and_phase<Dram> completions_;
  ResponseSender responses_;
  std::uint64_t requests_delayed_ = 0;
};

}  // namespace hsvsim::mem
