#include "tlm/sparse_memory.h"

#include <algorithm>
#include <cstring>

namespace hsvsim::mem {

void SparseMemory::read(std::uint64_t address, unsigned char* out, std::uint64_t bytes) const {
  while (bytes > 0) {
    const std::uint64_t offset = address % kPageBytes;
    const std::uint64_t n = std::min(bytes, kPageBytes - offset);
    const auto it = pages_.find(address / kPageBytes);
    if (it == pages_.end()) {
      std::memset(out, 0, n);
    } else {
      std::memcpy(out, it->second.get() + offset, n);
    }
    address += n;
    out += n;
    bytes -= n;
  }
}

unsigned char* SparseMemory::page(std::uint64_t address) {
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
