#pragma once
// Stage 2's tile fetches in the order of their use: each tile's depth and stencil reads go
// out up to `window` tiles before the pixel work that needs them (stage2.prefetch_tiles),
// across triangles; a tile whose depth the pair does not need is fetched without it. A tile that
// Stage 2 writes back after its read went out is forwarded from Stage 2's own copy, which is newer
// than the data read (a comparator on the tile addresses of the fetches in flight, in hardware).

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include "modules/frame_layout.h"
#include "modules/memory_port.h"
#include "tlm/traffic_class.h"

namespace hsvsim::modules {

class TileFetchQueue {
 public:
  using Start = std::function<MemoryPort::Ticket(mem::TrafficClass, std::uint64_t address,
                                                 void* data, std::uint32_t length)>;
  using Finish = std::function<void(const MemoryPort::Ticket&)>;

  // start / finish: the unit's startRead and finishRead.
  TileFetchQueue(const FrameLayout& layout, std::uint32_t depth_tile_bytes, std::uint32_t window,
                 Start start, Finish finish);

  // Queues the fetch of a tile, its stencil and, with `depth`, its depth; its reads go out
  // once fewer than `window` are ahead.
  void plan(std::int32_t tile, bool depth = true);
  // Waits for the oldest queued fetch, which must be of `tile`, and copies its stencil
  // bytes to `stencil`; false (nothing copied) when the tile was written back since its
  // read went out.
  bool take(std::int32_t tile, std::uint8_t* stencil);
  // Stage 2 wrote the tile back.
  void written(std::int32_t tile) { ++generation_[static_cast<std::size_t>(tile)]; }

  std::size_t queued() const { return fetches_.size(); }
  std::uint64_t forwarded() const { return forwarded_; }
  void closeFrame() { forwarded_ = 0; }

 private:
  struct Fetch {
    std::int32_t tile = 0;
    std::size_t slot = 0;
    std::uint64_t generation = 0;
    bool with_depth = true;
    MemoryPort::Ticket depth, stencil;
  };
  // Issues queued fetches while fewer than `window` are in flight.
  void issue();

  const FrameLayout& layout_;
  std::uint32_t depth_tile_bytes_, window_;
  Start start_;
  Finish finish_;
  std::deque<Fetch> fetches_;  // in the order of use
  std::size_t in_flight_ = 0;  // issued, not yet taken: the first in_flight_ of fetches_
  std::uint64_t next_slot_ = 0;
  std::vector<std::uint8_t> stencil_slots_, depth_slots_;
  std::vector<std::uint64_t> generation_;  // per tile: write-backs so far
  std::uint64_t forwarded_ = 0;
};

}  // namespace hsvsim::modules
