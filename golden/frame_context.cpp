#include "golden/frame_context.h"

namespace hsvsim::golden {

FrameContext::FrameContext(const Frame& f) : frame(f), depth(renderDepthPrepass(f, &prepass)) {
  const TriangleSetup setup(f.width, f.height);
  volumes.reserve(f.volumes.size());
  for (const ShadowVolume& v : f.volumes) volumes.push_back(prepareVolume(v, setup));
}

}  // namespace hsvsim::golden
