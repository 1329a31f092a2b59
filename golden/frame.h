#pragma once
// The command stream a frame is made of, as the GPU sees it after the vertex stage:
// clip-space occluder triangles for the depth pre-pass, then shadow volumes bracketed by
// BSV / ESV markers. This is the boundary between the application (stimuli) and the
// GPU (golden model and hardware model).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace hsvsim::golden {

// Homogeneous clip-space triangle; w may be 0 for vertices extruded to infinity.
struct ClipTriangle {
  std::array<glm::vec4, 3> v;
};

// How a shadow volume updates the stencil buffer (Z-fail: Carmack's reverse).
enum class StencilMethod : std::uint8_t { ZFail, ZPass };

// Window-space depth bounds of a volume (UltraShadow / EXT_depth_bounds_test).
struct DepthBounds {
  float zmin = 0.0f;
  float zmax = 1.0f;
};

struct ShadowVolume {
  std::uint32_t id = 0;
  StencilMethod method = StencilMethod::ZFail;
  std::optional<DepthBounds> bounds;
  std::vector<ClipTriangle> triangles;
};

struct Frame {
  std::uint32_t index = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  glm::mat4 view_projection{1.0f};  // metadata for external checks only
  glm::vec4 light{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<ClipTriangle> occluders;
  std::vector<ShadowVolume> volumes;
};

// Limits every producer and consumer of frames agrees on (docs/stream-format.md).
inline constexpr std::uint32_t kMaxFrameDimension = 16384;

}  // namespace hsvsim::golden
