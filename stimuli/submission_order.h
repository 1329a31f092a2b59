#pragma once
// The order in which a frame submits its shadow volumes, and the order of the triangles
// inside each volume (docs/scene-format.md `shadows.volume_order`, `shadows.triangle_order`):
// the paper leaves "in which order the shadow volumes should be submitted" open. Stencil
// increments and decrements commute, so every order gives the same shadow mask; what
// changes is the work the hierarchy skips and the traffic it makes.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::stimuli {

enum class VolumeOrder { AsBuilt, FrontToBack, BackToFront, LargestFirst, Random };
enum class TriangleOrder { AsBuilt, SilhouetteLoop, Morton };

struct SubmissionOrder {
  VolumeOrder volumes = VolumeOrder::AsBuilt;
  TriangleOrder triangles = TriangleOrder::AsBuilt;
  std::uint32_t seed = 1;  // of the random volume order, mixed with the frame index
};

// "as_built", "front_to_back", "back_to_front", "largest_first", "random"; nullopt otherwise.
std::optional<VolumeOrder> parseVolumeOrder(std::string_view name);
// "as_built", "silhouette_loop", "morton"; nullopt otherwise.
std::optional<TriangleOrder> parseTriangleOrder(std::string_view name);
const char* volumeOrderName(VolumeOrder order);
const char* triangleOrderName(TriangleOrder order);
inline constexpr const char* kVolumeOrderNames =
    "\"as_built\", \"front_to_back\", \"back_to_front\", \"largest_first\" or \"random\"";
inline constexpr const char* kTriangleOrderNames =
    "\"as_built\", \"silhouette_loop\" or \"morton\"";

// Reorders frame.volumes and numbers them again in their new order. `caster_distance[i]`
// is the distance from the eye to the centre of volume i's caster (front to back: nearest
// first); largest first is by the screen area the volume's clipped triangles cover.
// Ties keep the order as built.
void orderVolumes(golden::Frame& frame, const std::vector<float>& caster_distance,
                  VolumeOrder order, std::uint32_t seed);

// Sorts triangles by the Morton code of their centroid in normalized device coordinates
// (a 16-bit grid in x and y); triangles whose centroid lies behind the eye go last. Stable.
void sortByScreenMorton(std::vector<golden::ClipTriangle>& triangles);

}  // namespace hsvsim::stimuli
