#pragma once
// The delay stream's history-based vertex compression (paper Section 5.1, after Aila et
// al. 2003): positions only, a vertex already in the recent history is sent as an index.
// The golden model uses it to count ideal delay-stream bytes; the hardware model's
// delay-stream controller uses it to compress what it writes to the ring buffer. Format in docs/accounting.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::golden {

class DelayStreamEncoder {
 public:
  static constexpr int kHistorySize = 16;
  static constexpr std::size_t kTriangleHeaderBytes = 2;  // 3 x (hit bit + 4-bit index)
  static constexpr std::size_t kVertexBytes = 16;         // x, y, z, w as float32
  static constexpr std::size_t kStateBytes = 4;           // one render-state word

  // Bytes one triangle takes in the stream; updates the history. With out, appends them:
  // the header (per vertex, bit 4 a history hit and bits 0..3 its slot, packed from bit 0),
  // then x, y, z, w of every vertex that missed.
  std::size_t encodeTriangle(const ClipTriangle& tri, std::vector<std::uint8_t>* out = nullptr);
  // Bytes of a render-state change (the stencil method differs from the last volume's);
  // with out, appends the state word (the method in its low byte).
  std::size_t encodeVolumeStart(StencilMethod method, std::vector<std::uint8_t>* out = nullptr);
  void reset();

 private:
  std::array<std::array<std::uint32_t, 4>, kHistorySize> history_{};
  int history_count_ = 0;
  int next_slot_ = 0;
  bool has_state_ = false;
  StencilMethod state_ = StencilMethod::ZFail;
};

}  // namespace hsvsim::golden
