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

void VertexHistory::writeHeader(const std::array<int, 3>& slots, std::uint8_t* out) const {
  const std::uint32_t field_bits = 1 + index_bits_, hit = 1u << index_bits_;
  std::uint32_t header = 0;
  for (std::uint32_t k = 0; k < 3; ++k) {
    if (slots[k] >= 0) header |= (hit | static_cast<std::uint32_t>(slots[k])) << (field_bits * k);
  }
  for (std::size_t i = 0; i < headerBytes(); ++i)
    out[i] = static_cast<std::uint8_t>(header >> (8 * i));
}

std::array<int, 3> VertexHistory::readHeader(const std::uint8_t* in) const {
  std::uint32_t header = 0;
  for (std::size_t i = 0; i < headerBytes(); ++i) header |= std::uint32_t{in[i]} << (8 * i);
  const std::uint32_t field_bits = 1 + index_bits_, index_mask = (1u << index_bits_) - 1;
  std::array<int, 3> slots{};
  for (std::uint32_t k = 0; k < 3; ++k) {
    const std::uint32_t field = header >> (field_bits * k);
    slots[k] = (field >> index_bits_) & 1u ? static_cast<int>(field & index_mask) : -1;
  }
  return slots;
}

std::size_t DelayStreamEncoder::encodeTriangle(const ClipTriangle& tri,
                                               std::vector<std::uint8_t>* out) {
  const std::size_t header_at = out ? out->size() : 0;
  if (out) out->resize(out->size() + history_.headerBytes());
  std::size_t bytes = history_.headerBytes();
  std::array<int, 3> slots{};
  for (std::size_t k = 0; k < 3; ++k) {
    VertexHistory::Vertex bits{};
    std::memcpy(bits.data(), &tri.v[k][0], sizeof bits);
    slots[k] = history_.find(bits);
    if (slots[k] >= 0) continue;
    bytes += kVertexBytes;
    if (out) {
      const std::size_t at = out->size();
      out->resize(at + kVertexBytes);
      std::memcpy(out->data() + at, bits.data(), kVertexBytes);
    }
    history_.push(bits);
  }
  if (out) history_.writeHeader(slots, out->data() + header_at);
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
