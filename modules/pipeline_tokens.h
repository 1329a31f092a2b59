#pragma once
// What the units hand each other through their FIFOs: frame and volume markers, triangles,
// and the per-frame and per-volume state they share. On-chip state of a frame (zmin/zmax,
// Smin/Smax/FS, the counters) lives in FrameWork; the buffers in memory do not.

#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

#include <systemc>

#include "golden/counters.h"
#include "golden/depth_buffer.h"
#include "golden/frame.h"
#include "golden/hierarchical_stencil.h"
#include "golden/pixel_coverage.h"
#include "golden/prepared_volume.h"
#include "golden/shadow_renderer.h"
#include "golden/tile_grid.h"
#include "golden/tile_tests.h"

namespace hsvsim::modules {

// Simulated times of one frame's passes (absolute).
struct FrameTimes {
  sc_core::sc_time begin, prepass_end, shadow_end, lighting_end;
};

struct FrameWork {
  FrameWork(const golden::Frame& f, std::uint32_t tile_size)
      : frame(&f), grid(f.width, f.height, tile_size), hstencil(grid.tileCount()) {
    result.tiles.boundary.assign(grid.tileCount(), 0);
    result.tiles.per_pixel.assign(grid.tileCount(), 0);
    result.tiles.lowres_shadow.assign(grid.tileCount(), 0);
  }

  const golden::Frame* frame;
  golden::TileGrid grid;
  golden::TileDepthRange tile_depth;     // Z unit, on chip
  golden::HierarchicalStencil hstencil;  // Stage 2, on chip
  golden::Counters counters;
  golden::FrameResult result;  // the lighting pass's output
  FrameTimes times;
  std::uint64_t volumes_overflowed = 0;  // volumes Stage 2 started before Stage 1 finished
};

struct VolumeWork {
  const golden::ShadowVolume* source = nullptr;
  golden::PreparedVolume prepared;
  std::uint32_t psv_buffer = 0;
};

// A (set-up triangle, tile) pair Stage 1 classified, handed to Stage 2 with the triangle.
// Stage 2's own low-resolution rasterizer would find the same pairs (paper Figure 3).
struct PairVisit {
  std::uint32_t piece;
  std::int32_t tile;
  golden::RectCoverage coverage;
  golden::DepthRelation relation;
};

enum class TokenKind : std::uint8_t {
  FrameBegin,
  Volume,
  VolumeBegin,
  Triangle,
  VolumeEnd,
  FrameEnd
};

struct Token {
  TokenKind kind = TokenKind::FrameBegin;
  std::shared_ptr<FrameWork> frame;
  std::shared_ptr<VolumeWork> volume;  // Volume: only source is set (before setup)
  std::uint32_t triangle = 0;          // Triangle: input triangle index in the volume
};

std::ostream& operator<<(std::ostream& os, const Token& t);

}  // namespace hsvsim::modules
