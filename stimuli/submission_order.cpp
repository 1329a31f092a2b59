#include "stimuli/submission_order.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

#include <glm/vec4.hpp>

#include "stimuli/shadow_volume_builder.h"

namespace hsvsim::stimuli {
namespace {

// x's low 16 bits spread to the even bit positions.
std::uint32_t spreadBits(std::uint32_t x) {
  x &= 0xffffu;
  x = (x | (x << 8)) & 0x00ff00ffu;
  x = (x | (x << 4)) & 0x0f0f0f0fu;
  x = (x | (x << 2)) & 0x33333333u;
  x = (x | (x << 1)) & 0x55555555u;
  return x;
}

// [-1, 1] (clamped) onto 0..65535.
std::uint32_t gridCoordinate(float ndc) {
  const float unit = std::clamp(0.5f * (ndc + 1.0f), 0.0f, 1.0f);
  return static_cast<std::uint32_t>(unit * 65535.0f);
}

std::uint64_t mortonKey(const golden::ClipTriangle& t) {
  const glm::vec4 c = (t.v[0] + t.v[1] + t.v[2]) / 3.0f;
  if (!(c.w > 0.0f)) return std::uint64_t{1} << 32;
  return spreadBits(gridCoordinate(c.x / c.w)) | spreadBits(gridCoordinate(c.y / c.w)) << 1;
}

// A Fisher-Yates shuffle with the standard's mt19937, so that the order is the same with
// every standard library.
std::vector<std::size_t> shuffled(std::size_t n, std::uint32_t seed, std::uint32_t frame) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::seed_seq seeds{seed, frame};
  std::mt19937 rng(seeds);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  return order;
}

// The permutation that sorts by key (ascending), ties in the order as built.
template <typename Key>
std::vector<std::size_t> sortedBy(const std::vector<Key>& keys) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

std::vector<std::size_t> volumePermutation(const golden::Frame& frame,
                                           const std::vector<float>& distance, VolumeOrder order,
                                           std::uint32_t seed) {
  switch (order) {
    case VolumeOrder::FrontToBack:
      return sortedBy(distance);
    case VolumeOrder::BackToFront: {
      std::vector<float> negated(distance.size());
      std::transform(distance.begin(), distance.end(), negated.begin(), [](float d) { return -d; });
      return sortedBy(negated);
    }
    case VolumeOrder::LargestFirst: {
      std::vector<double> negated_area;
      negated_area.reserve(frame.volumes.size());
      for (const golden::ShadowVolume& v : frame.volumes) {
        negated_area.push_back(-clippedScreenArea(v.triangles, frame.width, frame.height));
      }
      return sortedBy(negated_area);
    }
    case VolumeOrder::Random:
      return shuffled(frame.volumes.size(), seed, frame.index);
    case VolumeOrder::AsBuilt:
      break;
  }
  std::vector<std::size_t> identity(frame.volumes.size());
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  return identity;
}

}  // namespace

const char* volumeOrderName(VolumeOrder order) {
  switch (order) {
    case VolumeOrder::FrontToBack:
      return "front_to_back";
    case VolumeOrder::BackToFront:
      return "back_to_front";
    case VolumeOrder::LargestFirst:
      return "largest_first";
    case VolumeOrder::Random:
      return "random";
    case VolumeOrder::AsBuilt:
      break;
  }
  return "as_built";
}

const char* triangleOrderName(TriangleOrder order) {
  switch (order) {
    case TriangleOrder::SilhouetteLoop:
      return "silhouette_loop";
    case TriangleOrder::Morton:
      return "morton";
    case TriangleOrder::AsBuilt:
      break;
  }
  return "as_built";
}

std::optional<VolumeOrder> parseVolumeOrder(std::string_view name) {
  for (VolumeOrder o : {VolumeOrder::AsBuilt, VolumeOrder::FrontToBack, VolumeOrder::BackToFront,
                        VolumeOrder::LargestFirst, VolumeOrder::Random}) {
    if (name == volumeOrderName(o)) return o;
  }
  return std::nullopt;
}

std::optional<TriangleOrder> parseTriangleOrder(std::string_view name) {
  for (TriangleOrder o :
       {TriangleOrder::AsBuilt, TriangleOrder::SilhouetteLoop, TriangleOrder::Morton}) {
    if (name == triangleOrderName(o)) return o;
  }
  return std::nullopt;
}

void orderVolumes(golden::Frame& frame, const std::vector<float>& caster_distance,
                  VolumeOrder order, std::uint32_t seed) {
  const std::vector<std::size_t> permutation =
      volumePermutation(frame, caster_distance, order, seed);
  std::vector<golden::ShadowVolume> volumes;
  volumes.reserve(frame.volumes.size());
  for (std::size_t i : permutation) {
    volumes.push_back(std::move(frame.volumes[i]));
    volumes.back().id = static_cast<std::uint32_t>(volumes.size() - 1);
  }
  frame.volumes = std::move(volumes);
}

void sortByScreenMorton(std::vector<golden::ClipTriangle>& triangles) {
  std::vector<std::uint64_t> keys;
  keys.reserve(triangles.size());
  for (const golden::ClipTriangle& t : triangles) keys.push_back(mortonKey(t));
  std::vector<golden::ClipTriangle> sorted;
  sorted.reserve(triangles.size());
  for (std::size_t i : sortedBy(keys)) sorted.push_back(triangles[i]);
  triangles = std::move(sorted);
}

}  // namespace hsvsim::stimuli
