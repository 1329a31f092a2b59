#include "modules/psv_free_list.h"

#include <algorithm>

namespace hsvsim::modules {

PsvFreeList::PsvFreeList(std::uint32_t buffers) : buffers_(buffers) {
  for (std::uint32_t b = buffers; b-- > 0;) free_.push_back(b);
}

std::uint32_t PsvFreeList::take(bool early) {
  const std::uint32_t b = free_.back();
  if (early) {
    released_early_.push_back(b);
  } else {
    free_.pop_back();
    ++locked_;
  }
  return b;
}

PsvFreeList::Release PsvFreeList::release(std::uint32_t buffer) {
  const auto early = std::find(released_early_.begin(), released_early_.end(), buffer);
  if (early != released_early_.end()) {
    released_early_.erase(early);
    return Release::OfAnEarlyOne;
  }
  if (buffer >= buffers_ || std::find(free_.begin(), free_.end(), buffer) != free_.end()) {
    return Release::NotLocked;
  }
  free_.push_back(buffer);
  --locked_;
  std::sort(free_.rbegin(), free_.rend());
  return Release::Done;
}

}  // namespace hsvsim::modules
