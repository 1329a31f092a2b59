#include "modules/ring_entries.h"

#include <algorithm>

#include "modules/unit_coverage.h"

namespace hsvsim::modules {

std::uint32_t RingEntries::skipFrameBegins() {
  std::uint32_t n = 0;
  while (!entries_.empty() && entries_.front().kind == RingEntryKind::FrameBegin) {
    entries_.pop_front();
    ++n;
  }
  return n;
}

void RingEntries::markClassified(const VolumeWork* volume) {
  classified_.push_back(volume);
  ++volumes_classified_;
}

bool RingEntries::isClassified(const VolumeWork* volume) const {
  return std::find(classified_.begin(), classified_.end(), volume) != classified_.end();
}

RingEntries::Next RingEntries::next(const VolumeWork* volume, bool writer_waiting) {
  const bool classified = isClassified(volume);
  if (entries_.empty() || entries_.front().volume != volume) {
    if (!classified) return Next::Wait;
    classified_.erase(std::find(classified_.begin(), classified_.end(), volume));
    if (started_early_ == volume) started_early_ = nullptr;
    return Next::VolumeEnd;
  }
  // A volume's entries wait until it is classified, unless the ring is full.
  if (!classified && started_early_ != volume) {
    if (!writer_waiting) return Next::Wait;
    started_early_ = volume;
    ++volumes_started_early_;
    unitCoverage().delay_stream.sample(1);
  }
  return Next::Entry;
}

bool RingEntries::frontGoesOut() const {
  if (entries_.empty() || entries_.front().kind == RingEntryKind::FrameBegin) return false;
  const VolumeWork* v = entries_.front().volume;
  return started_early_ == v || isClassified(v);
}

RingEntry RingEntries::take() {
  RingEntry e = std::move(entries_.front());
  entries_.pop_front();
  return e;
}

}  // namespace hsvsim::modules
