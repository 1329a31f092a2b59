#pragma once
// The loosely-timed DRAM's write queue: fr-fcfs's "reads before writes" without a
// scheduler. A write is acknowledged at once and left in its channel's queue; reads pass
// it. When a channel holds dram.write_drain_high writes it drains down to
// dram.write_drain_low, row hits first, then the oldest, as the approximately-timed
// controller drains (dram_controller.h). Its data moved when it was posted, so reads see it
// (the controller's write-to-read forwarding). A channel takes a write only while fewer
// than dram.queue_depth of its writes are queued or still being served, as the
// controller's queue holds them until served; a write that finds it full is acknowledged
// that much later (back-pressure). A drained write's time in the DRAM
// (request_time) starts at its drain: its wait in the queue is no one's. Plain C++ in
// command-clock cycles.

#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "config/dram_config.h"
#include "tlm/dram_timing_model.h"

namespace hsvsim::mem {

class DramWriteQueue {
 public:
  // Serves the drained writes through `timing`.
  DramWriteQueue(DramTimingModel& timing, const config::DramConfig& config);

  // Queues a write arriving at `arrival`, draining a channel that has reached its high
  // watermark; returns the cycle at which the write is acknowledged: its data beats on the
  // bus as if it were served at once.
  std::uint64_t post(std::uint64_t arrival, std::uint64_t address, std::uint64_t bytes);
  // Serves every queued write, none before `cycle`; returns the end of the last one's data
  // (`cycle` when none was queued).
  std::uint64_t drainAll(std::uint64_t cycle);

  std::uint64_t drains() const { return drains_; }  // write drains started this frame
  void closeFrame() { drains_ = 0; }

 private:
  struct Write {
    std::uint64_t arrival, address, bytes;
  };
  struct Channel {
    std::vector<Write> queued;  // in arrival order
    // When the drained writes still being served end, earliest first.
    std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> serving;
  };
  // The first cycle at or after `arrival` at which `ch` has room for a write.
  std::uint64_t room(Channel& ch, std::uint64_t arrival);
  // Serves writes of `ch` from `cycle` on until `keep` are left; returns the last end.
  std::uint64_t drain(Channel& ch, std::uint64_t cycle, std::size_t keep);

  DramTimingModel& timing_;
  config::DramConfig config_;
  std::vector<Channel> channels_;
  std::uint64_t drains_ = 0;
};

}  // namespace hsvsim::mem
