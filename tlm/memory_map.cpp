#include "tlm/memory_map.h"

#include <algorithm>
#include <stdexcept>

namespace hsvsim::mem {

void MemoryMap::add(MemoryRegion region) {
  if (region.size == 0) {
    throw std::invalid_argument("memory_map." + region.name + ": size must not be zero");
  }
  if (region.base + region.size < region.base) {
    throw std::invalid_argument("memory_map." + region.name + ": region wraps around");
  }
  for (const MemoryRegion& r : regions_) {
    if (region.base < r.end() && r.base < region.end()) {
      throw std::invalid_argument("memory_map." + region.name + ": overlaps region " + r.name);
    }
    if (r.name == region.name) {
      throw std::invalid_argument("memory_map." + region.name + ": defined twice");
    }
  }
  regions_.push_back(std::move(region));
  std::sort(regions_.begin(), regions_.end(),
            [](const MemoryRegion& a, const MemoryRegion& b) { return a.base < b.base; });
}

const MemoryRegion* MemoryMap::find(std::uint64_t address) const {
  // Few regions: a linear scan is the fastest lookup.
  for (const MemoryRegion& r : regions_) {
    if (r.contains(address)) return &r;
  }
  return nullptr;
}

const MemoryRegion* MemoryMap::find(const std::string& name) const {
  for (const MemoryRegion& r : regions_) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::uint64_t MemoryMap::end() const {
  return regions_.empty() ? 0 : regions_.back().end();
}

MemoryMap defaultMemoryMap(const FrameMemoryLayout& l) {
  auto align = [](std::uint64_t v) {
    return (v + kRegionAlignment - 1) / kRegionAlignment * kRegionAlignment;
  };
  const std::uint64_t pixels = std::uint64_t{l.width} * l.height;
  const std::uint64_t tiles = std::uint64_t{(l.width + l.tile_size - 1) / l.tile_size} *
                              ((l.height + l.tile_size - 1) / l.tile_size);
  MemoryMap map;
  std::uint64_t base = 0;
  auto place = [&](const char* name, std::uint64_t size) {
    map.add({name, base, align(size), 0});
    base += align(size);
  };
  place("z", pixels * l.depth_bytes);
  place("stencil", pixels * l.stencil_bytes);
  place("psv", std::uint64_t{l.psv_buffers} * align(tiles * l.psv_entry_bytes));
  place("delay_stream", l.delay_stream_bytes);
  return map;
}

}  // namespace hsvsim::mem
