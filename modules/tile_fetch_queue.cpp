#include "modules/tile_fetch_queue.h"

#include <algorithm>
#include <cstring>

#include <systemc>

namespace hsvsim::modules {

TileFetchQueue::TileFetchQueue(const FrameLayout& layout, std::uint32_t depth_tile_bytes,
                               std::uint32_t window, Start start, Finish finish)
    : layout_(layout),
      depth_tile_bytes_(depth_tile_bytes),
      window_(std::max<std::uint32_t>(1, window)),
      start_(std::move(start)),
      finish_(std::move(finish)),
      stencil_slots_(std::size_t{window_} * layout.tilePixels()),
      depth_slots_(std::size_t{window_} * depth_tile_bytes),
      generation_(static_cast<std::size_t>(layout.grid().tileCount()), 0) {}

void TileFetchQueue::plan(std::int32_t tile, bool depth) {
  Fetch f;
  f.tile = tile;
  f.with_depth = depth;
  fetches_.push_back(f);
  issue();
}

void TileFetchQueue::issue() {
  while (in_flight_ < window_ && in_flight_ < fetches_.size()) {
    Fetch& f = fetches_[in_flight_++];
    // The slot's previous fetch has been taken: at most window_ are in flight.
    f.slot = static_cast<std::size_t>(next_slot_++ % window_);
    f.generation = generation_[static_cast<std::size_t>(f.tile)];
    if (f.with_depth) {
      f.depth = start_(mem::TrafficClass::Depth, layout_.depthTile(f.tile),
                       &depth_slots_[f.slot * depth_tile_bytes_], depth_tile_bytes_);
    }
    f.stencil = start_(mem::TrafficClass::Stencil, layout_.stencilTile(f.tile),
                       &stencil_slots_[f.slot * layout_.tilePixels()], layout_.tilePixels());
  }
}

bool TileFetchQueue::take(std::int32_t tile, std::uint8_t* stencil) {
  if (fetches_.empty() || fetches_.front().tile != tile) {
    SC_REPORT_FATAL("hsvsim_tile_fetch_queue", "a tile taken out of the order it was planned in");
  }
  issue();
  const Fetch f = fetches_.front();
  if (f.with_depth) finish_(f.depth);
  finish_(f.stencil);
  const bool fresh = f.generation == generation_[static_cast<std::size_t>(tile)];
  if (fresh) {
    std::memcpy(stencil, &stencil_slots_[f.slot * layout_.tilePixels()], layout_.tilePixels());
  } else {
    ++forwarded_;
  }
  fetches_.pop_front();
  --in_flight_;
  issue();
  return fresh;
}

}  // namespace hsvsim::modules
