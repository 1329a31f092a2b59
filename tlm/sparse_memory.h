#pragma once
// Backing store that allocates a page on its first write; unwritten memory reads as zero.
// A 4096x4096 frame costs only the pages it touches.

#include <cstdint>
#include <memory>
#include <unordered_map>

namespace hsvsim::mem {

class SparseMemory {
 public:
  static constexpr std::uint64_t kPageBytes = 4096;

  explicit SparseMemory(std::uint64_t capacity) : capacity_(capacity) {}

  std::uint64_t capacity() const { return capacity_; }
  // Both require [address, address + bytes) within the capacity.
  void read(std::uint64_t address, unsigned char* out, std::uint64_t bytes) const;
  void write(std::uint64_t address, const unsigned char* in, std::uint64_t bytes);
  // The page holding address, allocated if needed: for DMI.
  unsigned char* page(std::uint64_t address);
  std::size_t pagesAllocated() const { return pages_.size(); }

 private:
  // The page of the last access: most accesses land in the same page as the one before.
  unsigned char* findPage(std::uint64_t page_index) const;

  std::uint64_t capacity_;
  std::unordered_map<std::uint64_t, std::unique_ptr<unsigned char[]>> pages_;
  mutable std::uint64_t last_index_ = ~std::uint64_t{0};
  mutable unsigned char* last_page_ = nullptr;
};

}  // namespace hsvsim::mem
