#include "golden/delay_stream_encoder.h"

#include <cstring>

namespace hsvsim::golden {

std::size_t DelayStreamEncoder::encodeTriangle(const ClipTriangle& tri,
                                               std::vector<std::uint8_t>* out) {
  std::size_t bytes = kTriangleHeaderBytes;
  std::uint16_t header = 0;
  const std::size_t header_at = out ? out->size() : 0;
  if (out) out->resize(out->size() + kTriangleHeaderBytes);
  for (int k = 0; k < 3; ++k) {
    std::array<std::uint32_t, 4> bits{};
    std::memcpy(bits.data(), &tri.v[k][0], sizeof bits);
    int slot = -1;
    for (int i = 0; i < history_count_ && slot < 0; ++i) slot = history_[i] == bits ? i : -1;
    if (slot >= 0) {
      header = static_cast<std::uint16_t>(header | (0x10 | slot) << (5 * k));
      continue;
    }
    bytes += kVertexBytes;
    if (out) {
      const std::size_t at = out->size();
      out->resize(at + kVertexBytes);
      std::memcpy(out->data() + at, bits.data(), kVertexBytes);
    }
    history_[next_slot_] = bits;
    next_slot_ = (next_slot_ + 1) % kHistorySize;
    if (history_count_ < kHistorySize) ++history_count_;
  }
  if (out) {
    (*out)[header_at] = static_cast<std::uint8_t>(header & 0xff);
    (*out)[header_at + 1] = static_cast<std::uint8_t>(header >> 8);
  }
  return bytes;
}

std::size_t DelayStreamEncoder::encodeVolumeStart(StencilMethod method,
                                                  std::vector<std::uint8_t>* out) {
  if (has_state_ && state_ == method) return 0;
  has_state_ = true;
  state_ = method;
  if (out) {
    out->push_back(static_cast<std::uint8_t>(method));
    out->insert(out->end(), kStateBytes - 1, 0);
  }
  return kStateBytes;
}

void DelayStreamEncoder::reset() {
  *this = DelayStreamEncoder{};
}

}  // namespace hsvsim::golden
