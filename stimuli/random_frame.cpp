#include "stimuli/random_frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "stimuli/shadow_volume_builder.h"
#include "stimuli/split_mix.h"
#include "stimuli/window_prism.h"

namespace hsvsim::stimuli {
namespace {

enum class Shape { Prism, Infinite, NearCrossing, Tiny, Huge, Degenerate, EdgeAligned, Open, Wrap };

class Generator {
 public:
  Generator(const RandomFrameOptions& o, golden::Frame& frame)
      : o_(o),
        w_(o.weights),
        rng_(o.seed * 0x9E3779B97F4A7C15ull + 0x6A09E667F3BCC909ull),
        frame_(frame) {}

  void occluders() {
    if (rng_.chance(w_.background)) {
      const float z = rng_.uniform(0.3f, 0.95f);
      const float big = 2.0f * static_cast<float>(std::max(frame_.width, frame_.height));
      const std::array<glm::vec4, 4> c{vertex(-big, -big, z), vertex(big, -big, z),
                                       vertex(big, big, z), vertex(-big, big, z)};
      frame_.occluders.push_back({{c[0], c[1], c[2]}});
      frame_.occluders.push_back({{c[0], c[2], c[3]}});
    }
    for (int i = rng_.integer(0, 6); i > 0; --i) {
      golden::ClipTriangle t;
      for (auto& v : t.v) v = randomVertex(-0.9f, 0.95f);
      frame_.occluders.push_back(t);
    }
  }

  void volumes() {
    const int n = rng_.chance(w_.many_volumes) ? rng_.integer(16, 40) : rng_.integer(1, 8);
    for (int i = 0; i < n; ++i) addVolume(volume(shape()));
  }

 private:
  // A vertex at window (x, y), NDC depth z, with a random clip w.
  glm::vec4 vertex(float x, float y, float z) {
    return windowToClip(frame_, x, y, z, rng_.uniform(0.5f, 3.0f));
  }

  // A vertex anywhere (coordinate()) at an NDC depth in [z_lo, z_hi].
  glm::vec4 randomVertex(float z_lo, float z_hi) {
    const float x = coordinate(frame_.width);
    const float y = coordinate(frame_.height);
    return vertex(x, y, rng_.uniform(z_lo, z_hi));
  }

  // A whole number of tiles, 1..4, either way.
  float tileSteps() {
    const float steps = static_cast<float>(rng_.integer(1, 4));
    return rng_.chance(0.5) ? steps * static_cast<float>(o_.tile_size)
                            : -steps * static_cast<float>(o_.tile_size);
  }

  // On a pixel centre, on a tile corner, or anywhere from a quarter of the screen before it
  // to a quarter after it.
  float coordinate(std::uint32_t extent) {
    const int last = static_cast<int>(extent) - 1;
    if (rng_.chance(w_.aligned)) {
      if (rng_.chance(0.5)) return static_cast<float>(rng_.integer(0, last)) + 0.5f;
      const int tile = static_cast<int>(o_.tile_size);
      return static_cast<float>(tile * rng_.integer(0, last / tile + 1));
    }
    const float e = static_cast<float>(extent);
    return rng_.uniform(-0.25f * e, 1.25f * e);
  }

  Shape shape() {
    const std::array<std::pair<double, Shape>, 9> weights{{{w_.prism, Shape::Prism},
                                                           {w_.infinite, Shape::Infinite},
                                                           {w_.near_crossing, Shape::NearCrossing},
                                                           {w_.tiny, Shape::Tiny},
                                                           {w_.huge, Shape::Huge},
                                                           {w_.degenerate, Shape::Degenerate},
                                                           {w_.edge_aligned, Shape::EdgeAligned},
                                                           {w_.open, Shape::Open},
                                                           {w_.wrap, Shape::Wrap}}};
    double total = 0;
    for (const auto& [weight, s] : weights) total += weight;
    if (!(total > 0)) throw std::invalid_argument("no volume shape has a weight");
    double pick = static_cast<double>(rng_.next() >> 11) * 0x1.0p-53 * total;
    for (const auto& [weight, s] : weights) {
      if (pick < weight) return s;
      pick -= weight;
    }
    return Shape::Prism;  // rounding at the top end
  }

  std::array<glm::vec3, 3> base(float depth_lo, float depth_hi) {
    std::array<glm::vec3, 3> b;
    for (auto& v : b) {
      v = {coordinate(frame_.width), coordinate(frame_.height), rng_.uniform(depth_lo, depth_hi)};
    }
    return b;
  }

  glm::vec3 offset(float pixels, float depth) {
    return {rng_.uniform(-pixels, pixels), rng_.uniform(-pixels, pixels),
            rng_.uniform(-depth, depth)};
  }

  std::vector<golden::ClipTriangle> prism(const std::array<glm::vec3, 3>& b, glm::vec3 d,
                                          bool to_infinity) {
    std::array<float, 3> w{};
    for (float& wi : w) wi = rng_.uniform(0.7f, 2.0f);
    return windowPrism(frame_, b, d, to_infinity, w);
  }

  std::vector<golden::ClipTriangle> volume(Shape s) {
    const float screen = static_cast<float>(std::max(frame_.width, frame_.height));
    switch (s) {
      case Shape::Prism: {
        const auto b = base(-0.6f, 0.6f);
        return prism(b, offset(40.0f, 0.3f), false);
      }
      case Shape::Infinite: {
        const auto b = base(-0.6f, 0.6f);
        return prism(b, offset(40.0f, 0.0f), true);
      }
      case Shape::NearCrossing: {
        // From in front of the near plane (NDC depth below -1) to behind it.
        const auto b = base(-1.8f, -0.95f);
        glm::vec3 d = offset(30.0f, 0.0f);
        d.z = rng_.uniform(0.4f, 1.2f);
        return prism(b, d, rng_.chance(0.3));
      }
      case Shape::Tiny: {
        const glm::vec3 at = base(-0.6f, 0.6f)[0];
        std::array<glm::vec3, 3> b;
        for (auto& v : b)
          v = at + glm::vec3{rng_.uniform(-1.5f, 1.5f), rng_.uniform(-1.5f, 1.5f), 0.0f};
        return prism(b, offset(2.0f, 0.2f), false);
      }
      case Shape::Huge: {
        std::array<glm::vec3, 3> b;
        for (auto& v : b) {
          v = {rng_.uniform(-screen, 2.0f * screen), rng_.uniform(-screen, 2.0f * screen),
               rng_.uniform(-0.6f, 0.6f)};
        }
        const glm::vec3 d = offset(screen, 0.3f);
        return prism(b, d, rng_.chance(0.3));
      }
      case Shape::Degenerate: {
        std::array<glm::vec3, 3> b = base(-0.6f, 0.6f);
        if (rng_.chance(0.5)) {
          b[1].y = b[2].y = b[0].y;  // along a pixel row
        } else {
          b[2] = 0.5f * (b[0] + b[1]);  // collinear
        }
        const glm::vec3 d = offset(40.0f, 0.3f);
        return prism(b, d, rng_.chance(0.25));
      }
      case Shape::EdgeAligned: {
        const float tile = static_cast<float>(o_.tile_size);
        glm::vec3 corner = base(-0.6f, 0.6f)[0];
        corner.x = tile * std::floor(corner.x / tile);
        corner.y = tile * std::floor(corner.y / tile);
        const float dx = tileSteps();
        const float dy = tileSteps();
        const std::array<glm::vec3, 3> b{corner, corner + glm::vec3(dx, 0.0f, 0.0f),
                                         corner + glm::vec3(0.0f, dy, 0.0f)};
        // Edge-on walls (no sideways sweep) or a sweep by whole tiles.
        glm::vec3 d(0.0f, 0.0f, rng_.uniform(-0.3f, 0.3f));
        if (rng_.chance(0.5)) {
          d.x = tile * static_cast<float>(rng_.integer(-3, 3));
          d.y = tile * static_cast<float>(rng_.integer(-3, 3));
        }
        return prism(b, d, false);
      }
      case Shape::Open: {
        const auto b = base(-0.6f, 0.6f);
        std::vector<golden::ClipTriangle> tris = prism(b, offset(40.0f, 0.3f), false);
        for (int drop = rng_.integer(1, 2); drop > 0 && tris.size() > 1; --drop) {
          tris.erase(tris.begin() + rng_.integer(0, static_cast<int>(tris.size()) - 1));
        }
        return tris;
      }
      case Shape::Wrap: {
        golden::ClipTriangle t;
        for (auto& v : t.v) v = randomVertex(-0.6f, 0.9f);
        return std::vector<golden::ClipTriangle>(static_cast<std::size_t>(rng_.integer(256, 280)),
                                                 t);
      }
    }
    return {};
  }

  void addVolume(std::vector<golden::ClipTriangle> tris) {
    golden::ShadowVolume v;
    v.id = static_cast<std::uint32_t>(frame_.volumes.size());
    v.method = clearOfNearPlane(tris) && rng_.chance(w_.zpass) ? golden::StencilMethod::ZPass
                                                               : golden::StencilMethod::ZFail;
    if (!rng_.chance(w_.no_bounds)) v.bounds = clippedDepthRange(tris, frame_.width, frame_.height);
    v.triangles = std::move(tris);
    frame_.volumes.push_back(std::move(v));
  }

  const RandomFrameOptions& o_;
  const RandomFrameWeights& w_;
  SplitMix rng_;
  golden::Frame& frame_;
};

}  // namespace

golden::Frame makeRandomFrame(const RandomFrameOptions& options) {
  golden::Frame frame;
  frame.width = options.width;
  frame.height = options.height;
  Generator g(options, frame);
  g.occluders();
  g.volumes();
  return frame;
}

}  // namespace hsvsim::stimuli
