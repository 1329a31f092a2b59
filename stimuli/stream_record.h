#pragma once
// One record of a frame stream, the unit both the text (.hsvs) and the binary (.hsvb)
// forms are made of (docs/stream-format.md).

#include <array>
#include <cstdint>

#include "golden/frame.h"

namespace hsvsim::stimuli {

enum class RecordKind : std::uint8_t {
  Frame = 1,
  Camera = 2,
  Light = 3,
  Occluder = 4,
  BeginVolume = 5,
  VolumeTriangle = 6,
  EndVolume = 7,
  EndFrame = 8,
};

struct StreamRecord {
  RecordKind kind = RecordKind::Frame;
  // Frame: index, width, height. BeginVolume: id.
  std::array<std::uint64_t, 3> ints{};
  // Camera: 16; Light: 4; Occluder / VolumeTriangle: 12; BeginVolume bounds: 2.
  std::array<float, 16> floats{};
  golden::StencilMethod method = golden::StencilMethod::ZFail;
  bool has_bounds = false;
};

// Largest |coordinate| a stream may carry: beyond it the guard-band clipping arithmetic
// of float32 could overflow.
inline constexpr float kMaxStreamCoordinate = 1.0e18f;

// What a stream can carry: finite and within kMaxStreamCoordinate (the reader's check, and
// the writer's before it writes).
inline bool isStorableCoordinate(float v) {
  return v >= -kMaxStreamCoordinate && v <= kMaxStreamCoordinate;
}

}  // namespace hsvsim::stimuli
