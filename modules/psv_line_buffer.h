#pragma once
// Stage 1's and Stage 2's port to the PSV cache: one access moves a whole cache line of
// entries (64 bytes by default: 32 tiles, two clear blocks of 8x8 tiles) into a line
// register, which the unit works on while the low-resolution rasterizer stays within the
// line. A changed line is written back when the rasterizer leaves it, and the units flush
// it before anything can wait, so the other stage (which shares a PSV buffer with this one
// when the delay stream overflows) always finds the entries in the cache. Lines never
// straddle two PSV buffers: buffers are aligned to mem::kRegionAlignment (4096 bytes), the
// largest line a cache accepts. The units' ideal counters still count one access per
// (triangle, tile) pair.
//
// Approximately timed, a load waits for its data, and the other stage could change the line
// between this buffer's load and its write-back; an interlock (PsvPool's line interlock)
// then holds the line from the load to the write-back, as the hardware's comparator on the
// two stages' line addresses would.

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace hsvsim::hw {

class PsvLineBuffer {
 public:
  // Moves `length` bytes between `data` and memory at `address`: a load when write is false.
  using Transfer = std::function<void(bool write, std::uint64_t address, std::uint8_t* data,
                                      std::uint32_t length)>;

  // Waits until this stage holds the line; lets it go.
  using Hold = std::function<void(std::uint64_t line)>;
  using Release = std::function<void()>;

  // line_bytes: the PSV cache's line size, a power of two.
  PsvLineBuffer(std::uint32_t line_bytes, Transfer transfer)
      : data_(line_bytes), transfer_(std::move(transfer)) {}

  void setInterlock(Hold hold, Release release) {
    hold_ = std::move(hold);
    release_ = std::move(release);
  }

  // The entry at address, loading its line first (after writing back a changed one).
  std::uint8_t* entry(std::uint64_t address) {
    const std::uint64_t line = address & ~std::uint64_t{data_.size() - 1};
    if (!valid_ || line != line_) {
      flush();
      if (hold_) hold_(line);
      transfer_(false, line, data_.data(), static_cast<std::uint32_t>(data_.size()));
      line_ = line;
      valid_ = true;
    }
    return data_.data() + (address - line);
  }
  void markChanged() { changed_ = true; }
  // Writes back the line if it changed, and forgets it.
  void flush() {
    if (valid_ && changed_) {
      transfer_(true, line_, data_.data(), static_cast<std::uint32_t>(data_.size()));
    }
    if (valid_ && release_) release_();
    valid_ = changed_ = false;
  }

 private:
  std::uint64_t line_ = 0;
  bool valid_ = false, changed_ = false;
  std::vector<std::uint8_t> data_;
  Transfer transfer_;
  Hold hold_;
  Release release_;
};

}  // namespace hsvsim::hw
