#include "golden/delay_stream_decoder.h"

#include <cstring>

namespace hsvsim::golden {

std::optional<ClipTriangle> DelayStreamDecoder::decodeTriangle(const std::uint8_t* bytes,
                                                               std::size_t size,
                                                               std::size_t& consumed) {
  consumed = 0;
  const std::size_t header_bytes = history_.headerBytes();
  if (size < header_bytes) return std::nullopt;
  std::uint32_t header = 0;
  for (std::size_t i = 0; i < header_bytes; ++i) header |= std::uint32_t{bytes[i]} << (8 * i);
  const std::uint32_t index_bits = history_.indexBits(), field_bits = 1 + index_bits;
  std::size_t at = header_bytes;
  ClipTriangle tri;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const std::uint32_t field = (header >> (field_bits * k)) & ((1u << field_bits) - 1);
    VertexHistory::Vertex bits{};
    if (field >> index_bits) {
      const VertexHistory::Vertex* hit = history_.at(field & ((1u << index_bits) - 1));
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
