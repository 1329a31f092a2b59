#include "tlm/dram_write_queue.h"

#include <algorithm>

namespace hsvsim::mem {

DramWriteQueue::DramWriteQueue(DramTimingModel& timing, const config::DramConfig& config)
    : timing_(timing), config_(config), channels_(config.channels) {}

std::uint64_t DramWriteQueue::post(std::uint64_t arrival, std::uint64_t address,
                                   std::uint64_t bytes) {
  std::uint64_t acknowledged = arrival;
  forEachInterleavePart(config_, address, bytes, [&](std::uint64_t a, std::uint64_t n) {
    std::vector<Write>& queue = channels_[timing_.decode(a).channel];
    queue.push_back({arrival, a, n});
    const std::uint64_t bursts = (a + n - 1) / config_.burstBytes() - a / config_.burstBytes() + 1;
    acknowledged =
        std::max(acknowledged, arrival + config_.t.tCWL + bursts * config_.burstCycles());
    if (queue.size() >= config_.write_drain_high) {
      ++drains_;
      drain(queue, arrival, config_.write_drain_low);
    }
  });
  return acknowledged;
}

std::uint64_t DramWriteQueue::drainAll(std::uint64_t cycle) {
  std::uint64_t end = cycle;
  for (std::vector<Write>& queue : channels_) end = std::max(end, drain(queue, cycle, 0));
  return end;
}

std::uint64_t DramWriteQueue::drain(std::vector<Write>& queue, std::uint64_t cycle,
                                    std::size_t keep) {
  std::uint64_t end = cycle;
  while (queue.size() > keep) {
    const auto hit = std::find_if(queue.begin(), queue.end(), [&](const Write& w) {
      return timing_.rowOpen(timing_.decode(w.address));
    });
    const auto next = hit != queue.end() ? hit : queue.begin();
    const Write w = *next;
    queue.erase(next);
    // The wait in the queue is not counted as the DRAM's contention: the writer had its
    // acknowledgement, and a write below the watermark waits for the frame's end.
    end = std::max(end, timing_.access(std::max(cycle, w.arrival), w.address, w.bytes, true));
  }
  return end;
}

}  // namespace hsvsim::mem
