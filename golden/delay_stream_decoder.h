#pragma once
// The inverse of DelayStreamEncoder: what the delay-stream controller recovers from the ring
// for Stage 2. It keeps the same vertex history, so it must see every triangle the encoder
// produced, in order.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "golden/frame.h"

namespace hsvsim::golden {

class DelayStreamDecoder {
 public:
  // Decodes one triangle from bytes[0, size); nothing when the bytes are short or name a
  // history slot not yet filled. consumed is set to the triangle's encoded size.
  std::optional<ClipTriangle> decodeTriangle(const std::uint8_t* bytes, std::size_t size,
                                             std::size_t& consumed);
  void reset();

 private:
  std::array<std::array<std::uint32_t, 4>, 16> history_{};
  int history_count_ = 0;
  int next_slot_ = 0;
};

}  // namespace hsvsim::golden
