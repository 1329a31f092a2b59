#include "support/test_frames.h"

#include "golden/pixel_coverage.h"
#include "golden/triangle_setup.h"
#include "stimuli/procedural_stream.h"
#include "stimuli/walkthrough.h"

namespace hsvsim::test {

glm::vec4 windowPoint(double x, double y, std::uint32_t width, std::uint32_t height, float z_ndc) {
  return {static_cast<float>(2.0 * x / width - 1.0), static_cast<float>(2.0 * y / height - 1.0),
          z_ndc, 1.0f};
}

std::vector<int> coverageCount(const std::vector<golden::ClipTriangle>& tris, std::uint32_t width,
                               std::uint32_t height) {
  std::vector<int> count(std::size_t{width} * height, 0);
  const golden::TriangleSetup setup(width, height);
  std::vector<golden::RasterTriangle> pieces;
  for (const auto& t : tris) setup.append(t, {false, false, false}, pieces);
  for (const auto& p : pieces) {
    golden::forEachCoveredPixel(p, p.bounds, [&](std::int32_t px, std::int32_t py) {
      ++count[static_cast<std::size_t>(py) * width + px];
    });
  }
  return count;
}

golden::Frame randomFrame(std::uint64_t seed, std::uint32_t width, std::uint32_t height) {
  stimuli::ProceduralOptions o;
  o.seed = seed;
  o.frame_index = static_cast<std::uint32_t>(seed % 97);
  o.width = width;
  o.height = height;
  o.casters = 3 + static_cast<int>(seed % 6);
  o.caster_sides_max = 6;
  o.adversarial = true;
  o.camera_in_shadow_chance = 0.2;
  return stimuli::makeProceduralFrame(o);
}

std::vector<golden::Frame> knightsAndRandomFrames(std::uint64_t last_seed) {
  stimuli::SceneDescription s = stimuli::resolveScene("knights");
  s.width = 320;
  s.height = 256;
  std::vector<golden::Frame> f{stimuli::Walkthrough(s).frame(0)};
  for (std::uint64_t seed = 101; seed <= last_seed; ++seed) {
    f.push_back(randomFrame(seed, 320, 256));
    f.back().index = static_cast<std::uint32_t>(seed);
  }
  return f;
}

}  // namespace hsvsim::test
