#pragma once
// The float32 depth buffer, the depth pre-pass over the occluders (LESS, cleared to 1.0)
// and the per-tile zmin / zmax the hierarchical tests use.

#include <cstdint>
#include <vector>

#include "golden/frame.h"
#include "golden/tile_grid.h"

namespace hsvsim::golden {

// Row-major pixels, row 0 at the bottom (window y up).
class DepthBuffer {
 public:
  DepthBuffer(std::uint32_t width, std::uint32_t height)
      : width_(width), height_(height), depth_(std::size_t{width} * height, 1.0f) {}

  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  float at(std::int32_t px, std::int32_t py) const { return depth_[index(px, py)]; }
  float& at(std::int32_t px, std::int32_t py) { return depth_[index(px, py)]; }
  const std::vector<float>& data() const { return depth_; }
  const float* row(std::int32_t py) const { return &depth_[index(0, py)]; }
  float* row(std::int32_t py) { return &depth_[index(0, py)]; }

 private:
  std::size_t index(std::int32_t px, std::int32_t py) const {
    return static_cast<std::size_t>(py) * width_ + static_cast<std::size_t>(px);
  }
  std::uint32_t width_, height_;
  std::vector<float> depth_;
};

struct TileDepthRange {
  std::vector<float> zmin, zmax;  // by tile index
};

struct DepthPrepassCounters {
  std::uint64_t triangles = 0;       // occluder triangles in the stream
  std::uint64_t pixels_tested = 0;   // covered pixels depth-tested
  std::uint64_t pixels_written = 0;  // pixels that passed LESS and were written
};

DepthBuffer renderDepthPrepass(const Frame& frame, DepthPrepassCounters* counters = nullptr);

TileDepthRange computeTileDepthRange(const DepthBuffer& depth, const TileGrid& grid);

}  // namespace hsvsim::golden
