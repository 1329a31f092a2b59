#include "golden/delay_stream_encoder.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace hsvsim::golden {

bool validHistoryEntries(std::uint32_t entries) {
  return entries >= 2 && entries <= VertexHistory::kMaxEntries && (entries & (entries - 1)) == 0;
}

VertexHistory::VertexHistory(std::uint32_t entries) : slots_(entries) {
  if (!validHistoryEntries(entries)) {
    throw std::invalid_argument("delay-stream history of " + std::to_string(entries) +
                                " entries: must be a power of two in 2..256");
  }
  while ((1u << index_bits_) < entries) ++index_bits_;
}

int VertexHistory::find(const Vertex& v) const {
  for (std::uint32_t i = 0; i < count_; ++i) {
    if (slots_[i] == v) return static_cast<int>(i);
  }
  return -1;
}

void VertexHistory::push(const Vertex& v) {
  slots_[next_] = v;
  next_ = (next_ + 1) % static_cast<std::uint32_t>(slots_.size());
  if (count_ < slots_.size()) ++count_;
}

void VertexHistory::clear() {
  count_ = next_ = 0;
}

std::size_t DelayStreamEncoder::encodeTriangle(const ClipTriangle& tri,
                                               std::vector<std::uint8_t>* out) {
  const std::size_t header_bytes = history_.headerBytes();
  const std::uint32_t field_bits = 1 + history_.indexBits();
  std::size_t bytes = header_bytes;
  std::uint32_t header = 0;
  const std::size_t header_at = out ? out->size() : 0;
  if (out) out->resize(out->size() + header_bytes);
  for (std::uint32_t k = 0; k < 3; ++k) {
    VertexHistory::Vertex bits{};
    std::memcpy(bits.data(), &tri.v[k][0], sizeof bits);
    const int slot = history_.find(bits);
    if (slot >= 0) {
      const std::uint32_t hit = 1u << history_.indexBits();
      header |= (hit | static_cast<std::uint32_t>(slot)) << (field_bits * k);
      continue;
    }
    bytes += kVertexBytes;
    if (out) {
      const std::size_t at = out->size();
      out->resize(at + kVertexBytes);
      std::memcpy(out->data() + at, bits.data(), kVertexBytes);
    }
    history_.push(bits);
  }
  if (out) {
    for (std::size_t i = 0; i < header_bytes; ++i) {
      (*out)[header_at + i] = static_cast<std::uint8_t>(header >> (8 * i));
    }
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
  history_.clear();
  has_state_ = false;
  state_ = StencilMethod::ZFail;
}

}  // namespace hsvsim::golden
