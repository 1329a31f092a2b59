#include "golden/delay_stream_encoder.h"

#include <cstring>

namespace hsvsim::golden {

std::size_t DelayStreamEncoder::encodeTriangle(const ClipTriangle& tri) {
  std::size_t bytes = kTriangleHeaderBytes;
  for (const glm::vec4& v : tri.v) {
    std::array<std::uint32_t, 4> bits{};
    std::memcpy(bits.data(), &v[0], sizeof bits);
    bool hit = false;
    for (int i = 0; i < history_count_ && !hit; ++i) hit = history_[i] == bits;
    if (hit) continue;
    bytes += kVertexBytes;
    history_[next_slot_] = bits;
    next_slot_ = (next_slot_ + 1) % kHistorySize;
    if (history_count_ < kHistorySize) ++history_count_;
  }
  return bytes;
}

std::size_t DelayStreamEncoder::encodeVolumeStart(StencilMethod method) {
  if (has_state_ && state_ == method) return 0;
  has_state_ = true;
  state_ = method;
  return kStateBytes;
}

void DelayStreamEncoder::reset() {
  *this = DelayStreamEncoder{};
}

}  // namespace hsvsim::golden
