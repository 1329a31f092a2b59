#pragma once
// What a memory transaction is for, so that bandwidth is counted where it happens
// (docs/hardware.md, docs/accounting.md).

#include <array>
#include <cstdint>
#include <string_view>

namespace hsvsim::mem {

enum class TrafficClass : std::uint8_t {
  Stencil,       // per-pixel stencil in the shadow pass
  Depth,         // depth reads in the shadow pass
  DepthPrepass,  // depth writes of the depth pre-pass
  Psv,           // PSV-buffer entries
  DelayStream,   // the delay-stream ring
  Lighting,      // stencil reads of the lighting pass
  Other,
};

inline constexpr std::size_t kTrafficClassCount = 7;

constexpr std::string_view trafficClassName(TrafficClass c) {
  constexpr std::array<std::string_view, kTrafficClassCount> names = {
      "stencil", "z", "z_prepass", "psv", "delay_stream", "lighting", "other"};
  return names[static_cast<std::size_t>(c)];
}

}  // namespace hsvsim::mem
