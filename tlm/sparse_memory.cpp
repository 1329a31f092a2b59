#include "tlm/sparse_memory.h"

#include <algorithm>
#include <cstring>

namespace hsvsim::mem {

unsigned char* SparseMemory::findPage(std::uint64_t page_index) const {
  if (page_index == last_index_) return last_page_;
  const auto it = pages_.find(page_index);
  if (it == pages_.end()) return nullptr;
  last_index_ = page_index;
  last_page_ = it->second.get();
  return last_page_;
}

void SparseMemory::read(std::uint64_t address, unsigned char* out, std::uint64_t bytes) const {
  while (bytes > 0) {
    const std::uint64_t offset = address % kPageBytes;
    const std::uint64_t n = std::min(bytes, kPageBytes - offset);
    const unsigned char* p = findPage(address / kPageBytes);
    if (!p) {
      std::memset(out, 0, n);
    } else {
      std::memcpy(out, p + offset, n);
    }
    address += n;
    out += n;
    bytes -= n;
  }
}

unsigned char* SparseMemory::page(std::uint64_t address) {
  if (unsigned char* p = findPage(address / kPageBytes)) return p;
  auto& p = pages_[address / kPageBytes];
  if (!p) p = std::make_unique<unsigned char[]>(kPageBytes);  // value-initialized: zero
  return p.get();
}

void SparseMemory::write(std::uint64_t address, const unsigned char* in, std::uint64_t bytes) {
  while (bytes > 0) {
    const std::uint64_t offset = address % kPageBytes;
    const std::uint64_t n = std::min(bytes, kPageBytes - offset);
    std::memcpy(page(address) + offset, in, n);
    address += n;
    in += n;
    bytes -= n;
  }
}

}  // namespace hsvsim::mem
