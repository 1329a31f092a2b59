#include "verify/frame_shrinker.h"

#include <cmath>

namespace hsvsim::verify {
namespace {

// Removes chunks of `items` (halves, quarters, ..., single items) for as long as `fails`
// holds without them.
template <typename T>
std::vector<T> dropWhileFailing(std::vector<T> items,
                                const std::function<bool(const std::vector<T>&)>& fails,
                                ShrinkBudget& budget) {
  for (std::size_t chunk = std::max<std::size_t>(items.size() / 2, 1); !items.empty(); chunk /= 2) {
    for (std::size_t at = 0; at < items.size() && !budget.spent();) {
      std::vector<T> candidate(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(at));
      const std::size_t end = std::min(items.size(), at + chunk);
      candidate.insert(candidate.end(), items.begin() + static_cast<std::ptrdiff_t>(end),
                       items.end());
      if (budget.take() && fails(candidate)) {
        items = std::move(candidate);
      } else {
        at = end;
      }
    }
    if (chunk == 1 || budget.spent()) break;
  }
  return items;
}

// Drops entries of one of the frame's lists (its volumes, its occluders) while it fails.
template <typename T>
void dropFromFrame(golden::Frame& frame, std::vector<T> golden::Frame::*list,
                   const std::function<bool(const golden::Frame&)>& fails, ShrinkBudget& budget) {
  frame.*list = dropWhileFailing<T>(
      frame.*list,
      [&](const std::vector<T>& kept) {
        golden::Frame candidate = frame;
        candidate.*list = kept;
        return fails(candidate);
      },
      budget);
}

golden::ClipTriangle rounded(golden::ClipTriangle t, float step) {
  for (auto& v : t.v) {
    for (int i = 0; i < 4; ++i) v[i] = std::round(v[i] / step) * step;
  }
  return t;
}

// Each triangle (through `at`) with the coarsest rounding that keeps the frame failing.
void roundCoordinates(golden::Frame& frame, golden::ClipTriangle& t,
                      const std::function<bool(const golden::Frame&)>& fails,
                      ShrinkBudget& budget) {
  for (const float step : {1.0f, 1.0f / 16.0f, 1.0f / 256.0f}) {
    const golden::ClipTriangle original = t;
    t = rounded(t, step);
    if (t.v == original.v) return;  // already this simple
    if (budget.take() && fails(frame)) return;
    t = original;
  }
}

}  // namespace

std::vector<std::string> shrinkSettings(
    std::vector<std::string> settings,
    const std::function<bool(const std::vector<std::string>&)>& fails, ShrinkBudget& budget) {
  return dropWhileFailing(std::move(settings), fails, budget);
}

golden::Frame shrinkFrame(golden::Frame frame,
                          const std::function<bool(const golden::Frame&)>& fails,
                          ShrinkBudget& budget) {
  dropFromFrame(frame, &golden::Frame::volumes, fails, budget);
  dropFromFrame(frame, &golden::Frame::occluders, fails, budget);
  for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
    frame.volumes[i].triangles = dropWhileFailing<golden::ClipTriangle>(
        frame.volumes[i].triangles,
        [&](const std::vector<golden::ClipTriangle>& triangles) {
          golden::Frame candidate = frame;
          candidate.volumes[i].triangles = triangles;
          return fails(candidate);
        },
        budget);
  }
  for (auto& t : frame.occluders) roundCoordinates(frame, t, fails, budget);
  for (auto& v : frame.volumes) {
    for (auto& t : v.triangles) roundCoordinates(frame, t, fails, budget);
  }
  for (std::uint32_t* extent : {&frame.width, &frame.height}) {
    while (*extent > 1 && !budget.spent()) {
      golden::Frame candidate = frame;
      *(extent == &frame.width ? &candidate.width : &candidate.height) = *extent / 2;
      if (!(budget.take() && fails(candidate))) break;
      frame = std::move(candidate);
    }
  }
  return frame;
}

}  // namespace hsvsim::verify
