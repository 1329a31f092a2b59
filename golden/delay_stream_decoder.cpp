#include "golden/delay_stream_decoder.h"

#include <cstring>

namespace hsvsim::golden {

std::optional<ClipTriangle> DelayStreamDecoder::decodeTriangle(const std::uint8_t* bytes,
                                                               std::size_t size,
                                                               std::size_t& consumed) {
  consumed = 0;
  const std::size_t header_bytes = history_.headerBytes();
  if (size < header_bytes) return std::nullopt;
  const std::array<int, 3> slots = history_.readHeader(bytes);
  std::size_t at = header_bytes;
  ClipTriangle tri;
  for (std::size_t k = 0; k < 3; ++k) {
    VertexHistory::Vertex bits{};
    if (slots[k] >= 0) {
      const VertexHistory::Vertex* hit = history_.at(static_cast<std::uint32_t>(slots[k]));
      if (!hit) return std::nullopt;
      bits = *hit;
    } else {
      if (size - at < DelayStreamEncoder::kVertexBytes) return std::nullopt;
      std::memcpy(bits.data(), bytes + at, DelayStreamEncoder::kVertexBytes);
      at += DelayStreamEncoder::kVertexBytes;
      history_.push(bits);
    }
    std::memcpy(&tri.v[k][0], bits.data(), sizeof bits);
  }
  consumed = at;
  return tri;
}

}  // namespace hsvsim::golden
