#pragma once
// The inverse of DelayStreamEncoder: what the delay-stream controller recovers from the ring
// for Stage 2. It keeps the same vertex history, so it must see every triangle the encoder
// produced, in order, and have the encoder's history size.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "golden/delay_stream_encoder.h"
#include "golden/frame.h"

namespace hsvsim::golden {

class DelayStreamDecoder {
 public:
  explicit DelayStreamDecoder(std::uint32_t history_entries = VertexHistory::kDefaultEntries)
      : history_(history_entries) {}

  // Decodes one triangle from bytes[0, size); nothing when the bytes are short or name a
  // history slot not yet filled. consumed is set to the triangle's encoded size.
  std::optional<ClipTriangle> decodeTriangle(const std::uint8_t* bytes, std::size_t size,
                                             std::size_t& consumed);
  void reset() { history_.clear(); }

 private:
  VertexHistory history_;
};

}  // namespace hsvsim::golden
