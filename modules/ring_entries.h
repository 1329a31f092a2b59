#pragma once
// The delay stream's entries as its controller keeps them beside the ring's bytes, and the
// reader's policy over them (paper Section 4.3.1), shared by the TLM unit
// (delay_stream.h) and the RTL twin's transactor (rtl/delay_stream_transactor.h): a
// volume's entries go to Stage 2 once its classification is complete, or earlier when the
// writer finds the ring full; the end of a classified volume is answered once its entries
// are read.

#include <cstdint>
#include <deque>
#include <vector>

#include "modules/delay_stream_controller.h"

namespace hsvsim::modules {

class RingEntries {
 public:
  // What the reader of a volume is given now.
  enum class Next {
    Wait,       // nothing yet
    VolumeEnd,  // every entry of the volume is read (the volume is forgotten)
    Entry,      // the oldest entry, the volume's: take() it
  };

  void push(RingEntry entry) { entries_.push_back(std::move(entry)); }
  // Drops the frame markers at the front; returns how many (the reader's history restarts
  // at each).
  std::uint32_t skipFrameBegins();
  void markClassified(const VolumeWork* volume);
  bool isClassified(const VolumeWork* volume) const;
  // The reader of `volume` asks; `writer_waiting`: the writer waits for space in the ring.
  Next next(const VolumeWork* volume, bool writer_waiting);
  RingEntry take();
  // Whether the oldest entry goes to its volume's reader whenever it asks: the volume is
  // classified or already started early (the reader may read it ahead).
  bool frontGoesOut() const;

  std::uint64_t volumesClassified() const { return volumes_classified_; }
  std::uint64_t volumesStartedEarly() const { return volumes_started_early_; }
  void closeFrame() { volumes_classified_ = volumes_started_early_ = 0; }

 private:
  std::deque<RingEntry> entries_;
  std::vector<const VolumeWork*> classified_;  // classified, their end not yet read
  const VolumeWork* started_early_ = nullptr;  // read before its classification completed
  std::uint64_t volumes_classified_ = 0, volumes_started_early_ = 0;
};

}  // namespace hsvsim::modules
