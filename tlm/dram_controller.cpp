#include "tlm/dram_controller.h"

#include <algorithm>
#include <stdexcept>

namespace hsvsim::mem {

DramController::DramController(DramTimingModel& timing, const config::DramConfig& config)
    : timing_(timing), config_(config), scheduler_(config.scheduler), channels_(config.channels) {
  for (Channel& ch : channels_) ch.ready_at.assign(config.banks, 0);
}

bool DramController::hasRoom(std::uint64_t address, std::uint64_t bytes) const {
  parts_needed_.assign(channels_.size(), 0);
  forEachInterleavePart(config_, address, bytes, [&](std::uint64_t a, std::uint64_t) {
    ++parts_needed_[timing_.decode(a).channel];
  });
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    if (channels_[c].queue.size() + parts_needed_[c] > config_.queue_depth) return false;
  }
  return true;
}

void DramController::enqueue(Tag tag, std::uint64_t address, std::uint64_t bytes, bool write,
                             std::uint64_t cycle) {
  Request r{tag, 0, cycle};
  forEachInterleavePart(config_, address, bytes, [&](std::uint64_t a, std::uint64_t n) {
    const DramAddress at = timing_.decode(a);
    Channel& ch = channels_[at.channel];
    ch.queue.push_back({tag, sequence_++, a, n, cycle, at, write});
    if (write) ++ch.writes;
    ++r.parts_left;
  });
  requests_.push_back(r);
}

bool DramController::bankReady(const Part& p, std::uint64_t cycle) const {
  return p.arrival <= cycle && channels_[p.at.channel].ready_at[p.at.bank] <= cycle;
}

std::optional<std::size_t> DramController::pick(Channel& ch, std::uint64_t cycle) {
  if (ch.queue.empty()) return std::nullopt;
  if (scheduler_ == config::DramScheduler::Fcfs) {
    if (bankReady(ch.queue.front(), cycle)) return 0;
    return std::nullopt;
  }
  if (!ch.draining && ch.writes >= config_.write_drain_high) {
    ch.draining = true;
    ++drains_;
  } else if (ch.draining && ch.writes <= config_.write_drain_low) {
    ch.draining = false;
  }
  // Lower is better: the class the channel prefers now, then a row hit; then the oldest.
  auto rank = [&](const Part& p) {
    return (p.write != ch.draining ? 2 : 0) + (timing_.rowOpen(p.at) ? 0 : 1);
  };
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < ch.queue.size(); ++i) {
    if (!bankReady(ch.queue[i], cycle)) continue;
    if (!best || rank(ch.queue[i]) < rank(ch.queue[*best])) best = i;
  }
  return best;
}

const std::vector<DramController::Completion>& DramController::dispatch(std::uint64_t cycle) {
  completed_.clear();
  for (Channel& ch : channels_) {
    while (const auto index = pick(ch, cycle)) {
      const Part p = ch.queue[*index];
      if (*index != 0) ++reordered_;
      ch.queue.erase(ch.queue.begin() + static_cast<std::ptrdiff_t>(*index));
      if (p.write) --ch.writes;
      timing_.addQueueing(cycle - p.arrival);
      const std::uint64_t done = timing_.access(cycle, p.address, p.bytes, p.write);
      ch.ready_at[p.at.bank] = timing_.lastColumnCommand(p.at.channel, p.at.bank) + 1;
      const auto r = std::find_if(requests_.begin(), requests_.end(),
                                  [&](const Request& q) { return q.tag == p.tag; });
      r->done = std::max(r->done, done);
      if (--r->parts_left == 0) {
        completed_.push_back({r->tag, r->done});
        requests_.erase(r);
      }
    }
  }
  return completed_;
}

std::optional<std::uint64_t> DramController::nextDecision(std::uint64_t cycle) const {
  std::optional<std::uint64_t> next;
  auto consider = [&](const Part& p) {
    const std::uint64_t at =
        std::max({cycle + 1, p.arrival, channels_[p.at.channel].ready_at[p.at.bank]});
    if (!next || at < *next) next = at;
  };
  for (const Channel& ch : channels_) {
    if (ch.queue.empty()) continue;
    if (scheduler_ == config::DramScheduler::Fcfs) {
      consider(ch.queue.front());
    } else {
      for (const Part& p : ch.queue) consider(p);
    }
  }
  return next;
}

}  // namespace hsvsim::mem
