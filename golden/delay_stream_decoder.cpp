#include "golden/delay_stream_decoder.h"

#include <cstring>

#include "golden/delay_stream_encoder.h"

namespace hsvsim::golden {

static_assert(DelayStreamEncoder::kHistorySize == 16, "the header holds 4-bit slots");

std::optional<ClipTriangle> DelayStreamDecoder::decodeTriangle(const std::uint8_t* bytes,
                                                               std::size_t size,
                                                               std::size_t& consumed) {
  consumed = 0;
  if (size < DelayStreamEncoder::kTriangleHeaderBytes) return std::nullopt;
  const unsigned header = bytes[0] | (unsigned{bytes[1]} << 8);
  std::size_t at = DelayStreamEncoder::kTriangleHeaderBytes;
  ClipTriangle tri;
  for (int k = 0; k < 3; ++k) {
    const unsigned field = (header >> (5 * k)) & 0x1f;
    std::array<std::uint32_t, 4> bits{};
    if (field & 0x10) {
      const int slot = static_cast<int>(field & 0xf);
      if (slot >= history_count_) return std::nullopt;
      bits = history_[slot];
    } else {
      if (size - at < DelayStreamEncoder::kVertexBytes) return std::nullopt;
      std::memcpy(bits.data(), bytes + at, DelayStreamEncoder::kVertexBytes);
      at += DelayStreamEncoder::kVertexBytes;
      history_[next_slot_] = bits;
      next_slot_ = (next_slot_ + 1) % DelayStreamEncoder::kHistorySize;
      if (history_count_ < DelayStreamEncoder::kHistorySize) ++history_count_;
    }
    std::memcpy(&tri.v[k][0], bits.data(), sizeof bits);
  }
  consumed = at;
  return tri;
}

void DelayStreamDecoder::reset() {
  *this = DelayStreamDecoder{};
}

}  // namespace hsvsim::golden
