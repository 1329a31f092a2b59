#pragma once
// The DRAM controller of the approximately-timed mode (docs/dram.md): a request queue per
// channel (dram.queue_depth entries) in front of the timing model, and a scheduler that
// decides, cycle by cycle of the command clock, which queued request each bank serves next.
//
// - fcfs: the oldest request of the channel goes next, once its bank has given its last
//   column command; nothing overtakes it (the loosely-timed mode's order, the reference).
// - fr-fcfs: of the requests whose bank is ready, row hits first, then the oldest; reads
//   before writes, except while draining writes: the drain starts when the channel holds
//   dram.write_drain_high writes and stops at dram.write_drain_low.
//
// A request is split at channel-interleave boundaries into parts, each of one bank and row;
// it completes when its last part's data has moved. Plain C++ in command-clock cycles, so
// that orders and times can be tested by hand; the TLM target (dram.h) drives it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/dram_config.h"
#include "tlm/dram_timing_model.h"

namespace hsvsim::mem {

class DramController {
 public:
  // What names a request in the completions (the TLM target's payload).
  using Tag = void*;

  // Uses `timing` (made with its command bus) for every access it dispatches.
  DramController(DramTimingModel& timing, const config::DramConfig& config);

  // Whether every channel the access touches has a free queue entry for its part.
  bool hasRoom(std::uint64_t address, std::uint64_t bytes) const;
  // Queues an access arriving at `cycle` (hasRoom must hold); `tag` names it in the
  // completions.
  void enqueue(Tag tag, std::uint64_t address, std::uint64_t bytes, bool write,
               std::uint64_t cycle);

  struct Completion {
    Tag tag;
    std::uint64_t done;  // the cycle its last data beat ends
  };
  // Dispatches, at `cycle`, every part the scheduler allows (requests arriving later
  // wait); returns the requests whose last part was dispatched, with their end cycles
  // (valid until the next call).
  const std::vector<Completion>& dispatch(std::uint64_t cycle);
  // The earliest cycle after `cycle` at which a queued part may be dispatched.
  std::optional<std::uint64_t> nextDecision(std::uint64_t cycle) const;

  std::uint64_t reordered() const { return reordered_; }  // parts that overtook an older one
  std::uint64_t drains() const { return drains_; }        // write drains started
  // Restarts the two counts above for a new frame (tlm/statistics.h).
  void closeFrame() { reordered_ = drains_ = 0; }

 private:
  struct Part {
    Tag tag;
    std::uint64_t sequence, address, bytes, arrival;
    DramAddress at;  // its bank and row
    bool write;
  };
  struct Request {
    Tag tag;
    std::uint32_t parts_left;
    std::uint64_t done;
  };
  struct Channel {
    std::vector<Part> queue;              // in arrival order
    std::vector<std::uint64_t> ready_at;  // per bank: the cycle after its last column command
    std::uint32_t writes = 0;
    bool draining = false;
  };

  bool bankReady(const Part& p, std::uint64_t cycle) const;
  // The index in ch.queue of the part to dispatch at `cycle`, or none.
  std::optional<std::size_t> pick(Channel& ch, std::uint64_t cycle);

  DramTimingModel& timing_;
  config::DramConfig config_;
  config::DramScheduler scheduler_;
  std::vector<Channel> channels_;
  std::vector<Request> requests_;                    // in flight, by enqueue order
  std::vector<Completion> completed_;                // dispatch's result
  mutable std::vector<std::uint32_t> parts_needed_;  // hasRoom's count per channel
  std::uint64_t sequence_ = 0, reordered_ = 0, drains_ = 0;
};

}  // namespace hsvsim::mem
