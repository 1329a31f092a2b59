#pragma once
// Stage 1's and Stage 2's port to the PSV entries: one access moves the entries of a whole
// row of a clear block (the up to 32 / tile_size adjacent tiles the low-resolution
// rasterizer visits one after the other: 8 bytes for 8x8 tiles), and changed entries are
// written back together when the rasterizer moves to another row or finishes a triangle.
// The units' ideal counters still count one access per (triangle, tile) pair.

#include <cstdint>
#include <cstring>

namespace hsvsim::hw {

class PsvRowBuffer {
 public:
  static constexpr std::uint32_t kMaxRowBytes = 16;  // 8 entries of 2 bytes (4x4 tiles)

  explicit PsvRowBuffer(std::uint32_t row_bytes) : row_bytes_(row_bytes) {}

  // The entry at address, loading its row with read(address, data, length) first; a row
  // with changes is first written back with write(address, data, length).
  template <typename Read, typename Write>
  std::uint8_t* entry(std::uint64_t address, Read&& read, Write&& write) {
    const std::uint64_t row = address & ~std::uint64_t{row_bytes_ - 1};
    if (!valid_ || row != row_) {
      flush(write);
      read(row, data_, row_bytes_);
      row_ = row;
      valid_ = true;
    }
    return data_ + (address - row);
  }
  void markChanged() { changed_ = true; }
  // Writes back the row if it changed, and forgets it.
  template <typename Write>
  void flush(Write&& write) {
    if (valid_ && changed_) write(row_, data_, row_bytes_);
    valid_ = changed_ = false;
  }

 private:
  std::uint32_t row_bytes_;
  std::uint64_t row_ = 0;
  bool valid_ = false, changed_ = false;
  std::uint8_t data_[kMaxRowBytes] = {};
};

}  // namespace hsvsim::hw
