#include "stimuli/procedural_stream.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "stimuli/frame_builder.h"
#include "stimuli/shadow_volume_builder.h"
#include "stimuli/split_mix.h"
#include "stimuli/window_prism.h"

namespace hsvsim::stimuli {
namespace {

constexpr float kPi = 3.14159265358979f;

golden::ClipTriangle toClip(const glm::mat4& vp, const std::array<glm::vec4, 3>& world) {
  return {{vp * world[0], vp * world[1], vp * world[2]}};
}

struct Caster {
  std::vector<glm::vec3> polygon;
};

Caster randomCaster(SplitMix& rng, int sides_max, float radius_scale) {
  const int sides = rng.integer(3, std::max(3, sides_max));
  const glm::vec3 centre(rng.uniform(-7.0f, 7.0f), rng.uniform(0.6f, 4.0f),
                         rng.uniform(-7.0f, 7.0f));
  const float radius = radius_scale * rng.uniform(0.3f, 1.6f);
  // A random plane through the centre, tilted at most ~60 degrees from horizontal.
  const glm::vec3 n =
      glm::normalize(glm::vec3(rng.uniform(-0.9f, 0.9f), 1.0f, rng.uniform(-0.9f, 0.9f)));
  const glm::vec3 u = glm::normalize(glm::cross(n, glm::vec3(0.3f, 0.1f, 1.0f)));
  const glm::vec3 v = glm::cross(n, u);
  const float phase = rng.uniform(0.0f, 2.0f * kPi);
  Caster c;
  for (int i = 0; i < sides; ++i) {
    const float a = phase + 2.0f * kPi * static_cast<float>(i) / static_cast<float>(sides);
    c.polygon.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return c;
}

void addVolume(golden::Frame& frame, std::vector<golden::ClipTriangle> tris, SplitMix& rng,
               double zpass_fraction) {
  golden::ShadowVolume v;
  v.id = static_cast<std::uint32_t>(frame.volumes.size());
  v.method = clearOfNearPlane(tris) && rng.chance(zpass_fraction) ? golden::StencilMethod::ZPass
                                                                  : golden::StencilMethod::ZFail;
  v.bounds = clippedDepthRange(tris, frame.width, frame.height);
  v.triangles = std::move(tris);
  frame.volumes.push_back(std::move(v));
}

// A window coordinate on a pixel centre, a tile corner (multiple of 4) or anywhere.
float alignedCoordinate(SplitMix& rng, std::uint32_t extent) {
  const int kind = rng.integer(0, 2);
  const float pixel = static_cast<float>(rng.integer(0, static_cast<int>(extent) - 1));
  if (kind == 0) return pixel + 0.5f;
  if (kind == 1) return 4.0f * std::floor(pixel / 4.0f);
  return rng.uniform(-0.25f * static_cast<float>(extent), 1.25f * static_cast<float>(extent));
}

void addAdversarial(golden::Frame& frame, SplitMix& rng, double zpass_fraction) {
  // Occluders with vertices on pixel centres and tile corners.
  for (int i = rng.integer(1, 4); i > 0; --i) {
    golden::ClipTriangle t;
    for (auto& v : t.v) {
      v = windowToClip(frame, alignedCoordinate(rng, frame.width),
                       alignedCoordinate(rng, frame.height), rng.uniform(-0.6f, 0.9f),
                       rng.uniform(0.5f, 3.0f));
    }
    frame.occluders.push_back(t);
  }
  // Prisms built in window space: edge-aligned, degenerate, edge-on walls, or swept to
  // infinity (w = 0) where near and far clipping open them.
  for (int i = rng.integer(1, 4); i > 0; --i) {
    std::array<glm::vec3, 3> base;
    for (auto& b : base) {
      b = {alignedCoordinate(rng, frame.width), alignedCoordinate(rng, frame.height),
           rng.uniform(-0.6f, 0.6f)};
    }
    const int shape = rng.integer(0, 3);
    if (shape == 0) base[2].y = base[1].y = base[0].y + 0.0f * base[2].y;  // degenerate
    if (shape == 1) base[1].x = base[0].x;                                 // edge-aligned
    glm::vec3 offset(rng.uniform(-40.0f, 40.0f), rng.uniform(-40.0f, 40.0f),
                     rng.uniform(-0.3f, 0.3f));
    const bool to_infinity = rng.chance(0.25);
    // A sweep to infinity stays at constant depth: a point at infinity with z != 0 lies
    // beyond the near or the far plane, and a far-clipped volume is not closed, which no
    // algorithm but BF can render correctly (docs/golden.md).
    if (!to_infinity && rng.chance(0.3)) offset.x = offset.y = 0.0f;  // edge-on walls
    std::array<float, 3> w{};
    for (float& wi : w) wi = rng.uniform(0.7f, 2.0f);
    std::vector<golden::ClipTriangle> tris = windowPrism(frame, base, offset, to_infinity, w);
    addVolume(frame, std::move(tris), rng, zpass_fraction);
  }
}

}  // namespace

golden::Frame makeProceduralFrame(const ProceduralOptions& o) {
  SplitMix rng(o.seed * 0x100000001B3ull + 0x2545F4914F6CDD1Dull);
  golden::Frame frame;
  frame.index = o.frame_index;
  frame.width = o.width;
  frame.height = o.height;

  std::vector<Caster> casters;
  casters.reserve(static_cast<std::size_t>(std::max(o.casters, 0)));
  for (int i = 0; i < o.casters; ++i)
    casters.push_back(randomCaster(rng, o.caster_sides_max, o.caster_radius_scale));

  // The light circles over the scene as the frame index advances.
  const float t = static_cast<float>(o.frame_index) * 0.35f + rng.uniform(0.0f, 2.0f * kPi);
  if (rng.chance(0.2)) {
    frame.light = glm::vec4(glm::normalize(glm::vec3(std::cos(t), 2.5f, std::sin(t))), 0.0f);
  } else {
    frame.light = {6.0f * std::cos(t), rng.uniform(7.0f, 12.0f), 6.0f * std::sin(t), 1.0f};
  }

  glm::vec3 eye, target(0.0f, 0.5f, 0.0f);
  if (!casters.empty() && rng.chance(o.camera_in_shadow_chance)) {
    // Just below a caster, away from the light: inside its shadow volume.
    const glm::vec3 c = casters[0].polygon[0] * 0.5f + casters[0].polygon[1] * 0.25f +
                        casters[0].polygon[2] * 0.25f;
    const glm::vec3 away = frame.light.w == 0.0f ? -glm::vec3(frame.light)
                                                 : glm::normalize(c - glm::vec3(frame.light));
    eye = c + 0.3f * away;
    target = eye + glm::vec3(rng.uniform(-1.0f, 1.0f), -0.4f, rng.uniform(-1.0f, 1.0f));
  } else {
    const float a = rng.uniform(0.0f, 2.0f * kPi), r = rng.uniform(10.0f, 17.0f);
    eye = {r * std::cos(a), rng.uniform(3.0f, 10.0f), r * std::sin(a)};
  }
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.fovy_radians = 0.9f;
  camera.near = 0.1f;
  const glm::mat4 vp =
      camera.viewProjection(static_cast<float>(o.width) / static_cast<float>(o.height));
  frame.view_projection = vp;

  // Floor: a 12 x 12 grid of quads.
  constexpr int kFloorCells = 12;
  constexpr float kFloorHalf = 16.0f;
  for (int i = 0; i < kFloorCells; ++i) {
    for (int j = 0; j < kFloorCells; ++j) {
      auto corner = [&](int a, int b) {
        return glm::vec4(
            -kFloorHalf + 2.0f * kFloorHalf * static_cast<float>(a) / kFloorCells, 0.0f,
            -kFloorHalf + 2.0f * kFloorHalf * static_cast<float>(b) / kFloorCells, 1.0f);
      };
      frame.occluders.push_back(toClip(vp, {corner(i, j), corner(i, j + 1), corner(i + 1, j + 1)}));
      frame.occluders.push_back(toClip(vp, {corner(i, j), corner(i + 1, j + 1), corner(i + 1, j)}));
    }
  }
  // Casters are occluders too; their light caps are the same triangles.
  std::vector<std::vector<golden::ClipTriangle>> volumes;
  for (const Caster& c : casters) {
    std::vector<golden::ClipTriangle> tris;
    for (const auto& w : polygonShadowVolume(c.polygon, frame.light)) tris.push_back(toClip(vp, w));
    const std::size_t cap = c.polygon.size() - 2;
    for (std::size_t i = 0; i < cap && i < tris.size(); ++i) frame.occluders.push_back(tris[i]);
    volumes.push_back(std::move(tris));
  }
  if (o.adversarial) addAdversarial(frame, rng, o.zpass_fraction);
  for (auto& tris : volumes) addVolume(frame, std::move(tris), rng, o.zpass_fraction);
  return frame;
}

ProceduralOptions benchmarkStreamOptions(std::uint32_t index) {
  ProceduralOptions o;
  o.seed = 2004;
  o.frame_index = index;
  o.casters = 120;
  o.caster_sides_max = 96;
  o.camera_in_shadow_chance = 0.0;
  return o;
}

ProceduralOptions largeCasterOptions(std::uint32_t width, std::uint32_t height, int casters) {
  ProceduralOptions o = benchmarkStreamOptions(0);
  o.width = width;
  o.height = height;
  o.casters = casters;
  o.caster_sides_max = 6;
  o.caster_radius_scale = 3.0f;
  return o;
}

std::vector<golden::Frame> makeBenchmarkStream() {
  std::vector<golden::Frame> frames;
  for (std::uint32_t i = 0; i < 4; ++i)
    frames.push_back(makeProceduralFrame(benchmarkStreamOptions(i)));
  return frames;
}

}  // namespace hsvsim::stimuli
