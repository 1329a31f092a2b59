#pragma once
// The memory system's part of the functional coverage model (docs/verification.md): what
// each cache did with each line access, and what each DRAM burst found in its bank.

#include <cstddef>
#include <string>

#include "tlm/coverage.h"

namespace hsvsim::mem {

enum CacheEvent : std::size_t {
  kCacheReadHit,
  kCacheReadMiss,
  kCacheWriteHit,
  kCacheWriteMiss,
  kCacheMergedMiss,      // a miss on a line already being filled (approximately timed)
  kCacheDirtyEviction,   // a dirty victim written back
  kCacheRequestDelayed,  // END_REQ waited for a miss register or write-buffer entry
};

// cache.access: the cross of the cache (psv, z, stencil) and the event.
Coverpoint& cacheCoverage();
// The cache's row: its module name without "_cache" (z_cache: z); kNotCovered for a cache
// that is none of the pipeline's (the tests' own).
inline constexpr std::size_t kNotCovered = static_cast<std::size_t>(-1);
std::size_t cacheCoverageRow(const std::string& module_basename);

enum DramEvent : std::size_t {
  kDramRowHit,
  kDramRowMiss,
  kDramRowConflict,
  kDramRefreshCollision,  // the burst arrived while a refresh held its channel
};

// dram.burst: the cross of what a burst found and its direction (read, write).
Coverpoint& dramCoverage();

}  // namespace hsvsim::mem
