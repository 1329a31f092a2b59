#pragma once
// The PSV pool's buffers (paper Section 5) as a free list: a lock takes the lowest-numbered
// free buffer, a release gives a locked one back. With the psv-pool-releases-early fault a
// lock leaves its buffer free, and that buffer's own release later is ignored. The TLM pool
// (psv_pool.h) keeps its buffers in one; the RTL pool's transactor keeps one beside the
// block as its TLM twin and compares every lock with it (twin_disagreement.h).

#include <cstdint>
#include <vector>

namespace hsvsim::modules {

class PsvFreeList {
 public:
  explicit PsvFreeList(std::uint32_t buffers);

  bool empty() const { return free_.empty(); }
  std::uint32_t locked() const { return locked_; }
  // Takes the lowest free buffer (the list must not be empty); `early`: the fault fires on
  // this lock.
  std::uint32_t take(bool early);
  enum class Release {
    Done,          // the buffer is free again
    OfAnEarlyOne,  // a buffer the fault left free: nothing to do
    NotLocked,     // a free buffer, or one out of range: an error
  };
  Release release(std::uint32_t buffer);

 private:
  std::uint32_t buffers_, locked_ = 0;
  std::vector<std::uint32_t> free_;            // lowest index on top
  std::vector<std::uint32_t> released_early_;  // by the fault; their own release is ignored
};

}  // namespace hsvsim::modules
