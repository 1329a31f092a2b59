#pragma once
// The address map of the shadow-volume memory traffic (docs/memory-map.md): regions for the
// depth buffer, the stencil buffer, the pool of PSV buffers and the delay-stream ring, laid
// out one after the other on page boundaries. Each region says which router output serves
// it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsvsim::mem {

struct MemoryRegion {
  std::string name;
  std::uint64_t base = 0;
  std::uint64_t size = 0;
  unsigned target = 0;  // router output
  std::uint64_t end() const { return base + size; }
  bool contains(std::uint64_t address) const { return address >= base && address - base < size; }
};

class MemoryMap {
 public:
  // Regions must not overlap and must have a non-zero size; throws std::invalid_argument
  // naming the region otherwise.
  void add(MemoryRegion region);

  // The region holding address, if any.
  const MemoryRegion* find(std::uint64_t address) const;
  const MemoryRegion* find(const std::string& name) const;
  const std::vector<MemoryRegion>& regions() const { return regions_; }
  std::uint64_t end() const;

 private:
  std::vector<MemoryRegion> regions_;  // sorted by base
};

// What the default layout is sized from.
struct FrameMemoryLayout {
  std::uint32_t width = 1280, height = 1024;
  std::uint32_t tile_size = 8;
  std::uint32_t depth_bytes = 4;      // per pixel
  std::uint32_t stencil_bytes = 1;    // per pixel
  std::uint32_t psv_buffers = 4;      // PSV buffers in the pool
  std::uint32_t psv_entry_bytes = 2;  // per tile
  std::uint64_t delay_stream_bytes = 1 << 20;
};

inline constexpr std::uint64_t kRegionAlignment = 4096;

// Regions "z", "stencil", "psv", "delay_stream" in that order from address 0, all served
// by router output 0.
MemoryMap defaultMemoryMap(const FrameMemoryLayout& layout);

}  // namespace hsvsim::mem
