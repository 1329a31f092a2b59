#include "tlm/dram_write_queue.h"

#include <algorithm>

namespace hsvsim::mem {

DramWriteQueue::DramWriteQueue(DramTimingModel& timing, const config::DramConfig& config)
    : timing_(timing), config_(config), channels_(config.channels) {}

std::uint64_t DramWriteQueue::post(std::uint64_t arrival, std::uint64_t address,
                                   std::uint64_t bytes) {
  std::uint64_t acknowledged = arrival;
  forEachInterleavePart(config_, address, bytes, [&](std::uint64_t a, std::uint64_t n) {
    Channel& ch = channels_[timing_.decode(a).channel];
    const std::uint64_t taken = room(ch, arrival);
    ch.queued.push_back({taken, a, n});
    const std::uint64_t bursts = (a + n - 1) / config_.burstBytes() - a / config_.burstBytes() + 1;
    acknowledged = std::max(acknowledged, taken + config_.t.tCWL + bursts * config_.burstCycles());
    if (ch.queued.size() >= config_.write_drain_high) {
      ++drains_;
      drain(ch, taken, config_.write_drain_low);
    }
  });
  return acknowledged;
}

std::uint64_t DramWriteQueue::room(Channel& ch, std::uint64_t arrival) {
  std::uint64_t cycle = arrival;
  while (!ch.serving.empty() && (ch.serving.top() <= cycle ||
                                 ch.queued.size() + ch.serving.size() >= config_.queue_depth)) {
    cycle = std::max(cycle, ch.serving.top());
    ch.serving.pop();
  }
  return cycle;
}

std::uint64_t DramWriteQueue::drainAll(std::uint64_t cycle) {
  std::uint64_t end = cycle;
  for (Channel& ch : channels_) end = std::max(end, drain(ch, cycle, 0));
  return end;
}

std::uint64_t DramWriteQueue::drain(Channel& ch, std::uint64_t cycle, std::size_t keep) {
  std::uint64_t end = cycle;
  while (ch.queued.size() > keep) {
    const auto hit = std::find_if(ch.queued.begin(), ch.queued.end(), [&](const Write& w) {
      return timing_.rowOpen(timing_.decode(w.address));
    });
    const auto next = hit != ch.queued.end() ? hit : ch.queued.begin();
    const Write w = *next;
    ch.queued.erase(next);
    // The wait in the queue is not counted as the DRAM's contention: the writer had its
    // acknowledgement, and a write below the watermark waits for the frame's end.
    const std::uint64_t done = timing_.access(std::max(cycle, w.arrival), w.address, w.bytes, true);
    ch.serving.push(done);
    end = std::max(end, done);
  }
  return end;
}

}  // namespace hsvsim::mem
