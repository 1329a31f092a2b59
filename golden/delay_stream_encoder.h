#pragma once
// The delay stream's history-based vertex compression (paper Section 5.1, after Aila et
// al. 2003): positions only, a vertex already in the recent history is sent as an index.
// The golden model uses it to count ideal delay-stream bytes; the hardware model's
// delay-stream controller uses it to compress what it writes to the ring buffer. Format in
// docs/accounting.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::golden {

// The vertex history both ends of the stream keep: a FIFO of the last `entries` vertices
// that missed it, and the triangle header its size implies.
class VertexHistory {
 public:
  static constexpr std::uint32_t kDefaultEntries = 16;
  static constexpr std::uint32_t kMaxEntries = 256;  // 3 x (1 + 8) header bits fit 32
  // `entries`: a power of two in 2..kMaxEntries, else std::invalid_argument.
  explicit VertexHistory(std::uint32_t entries = kDefaultEntries);

  using Vertex = std::array<std::uint32_t, 4>;  // x, y, z, w as float32 bits
  // The slot holding `v`, or -1.
  int find(const Vertex& v) const;
  const Vertex* at(std::uint32_t slot) const { return slot < count_ ? &slots_[slot] : nullptr; }
  void push(const Vertex& v);
  void clear();

  // A triangle's header: per vertex a hit bit above its slot, packed from bit 0, in whole
  // bytes, least significant first. `slots[k]` is vertex k's slot, or -1 for a miss.
  std::size_t headerBytes() const { return (3 * (1 + index_bits_) + 7) / 8; }
  void writeHeader(const std::array<int, 3>& slots, std::uint8_t* out) const;
  std::array<int, 3> readHeader(const std::uint8_t* in) const;

 private:
  std::vector<Vertex> slots_;
  std::uint32_t index_bits_ = 0, count_ = 0, next_ = 0;
};

// Whether `entries` is a history size the encoding allows.
bool validHistoryEntries(std::uint32_t entries);

class DelayStreamEncoder {
 public:
  static constexpr std::size_t kVertexBytes = 16;  // x, y, z, w as float32
  static constexpr std::size_t kStateBytes = 4;    // one render-state word

  explicit DelayStreamEncoder(std::uint32_t history_entries = VertexHistory::kDefaultEntries)
      : history_(history_entries) {}

  // Bytes one triangle takes in the stream; updates the history. With out, appends them:
  // the header (per vertex a hit bit above its history index, packed from bit 0), then
  // x, y, z, w of every vertex that missed.
  std::size_t encodeTriangle(const ClipTriangle& tri, std::vector<std::uint8_t>* out = nullptr);
  // Bytes of a render-state change (the stencil method differs from the last volume's);
  // with out, appends the state word (the method in its low byte).
  std::size_t encodeVolumeStart(StencilMethod method, std::vector<std::uint8_t>* out = nullptr);
  void reset();

 private:
  VertexHistory history_;
  bool has_state_ = false;
  StencilMethod state_ = StencilMethod::ZFail;
};

}  // namespace hsvsim::golden
