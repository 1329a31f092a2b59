#pragma once
// An external reference for the golden model: Mesa's OpenGL (OSMesa, llvmpipe) renders a
// frame's depth pre-pass and two-sided stencil shadow pass into a GL_DEPTH32F_STENCIL8
// framebuffer object, from the same clip-space vertices.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::testbench {

struct GlFrameResult {
  std::vector<std::uint8_t> stencil;  // row 0 at the bottom
  std::vector<float> depth;
};

class OsmesaStencilRenderer {
 public:
  OsmesaStencilRenderer();
  ~OsmesaStencilRenderer();
  OsmesaStencilRenderer(const OsmesaStencilRenderer&) = delete;
  OsmesaStencilRenderer& operator=(const OsmesaStencilRenderer&) = delete;

  GlFrameResult render(const golden::Frame& frame);
  std::string rendererName() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hsvsim::testbench
