#include "modules/lighting_unit.h"

#include <cstring>

#include "golden/shade_span.h"
#include "modules/depth_snapshot.h"

namespace hsvsim::modules {

LightingUnit::LightingUnit(const sc_core::sc_module_name& name,
                           const config::PipelineConfig& config, const FrameLayout& layout,
                           golden::Algorithm algorithm,
                           std::function<void(sc_core::sc_time&)> end_of_frame)
    : Unit(name, config, config.lighting.outstanding),
      params_(config.lighting),
      layout_(layout),
      algorithm_(algorithm),
      end_of_frame_(std::move(end_of_frame)),
      depth_(static_cast<std::uint32_t>(layout.grid().width()),
             static_cast<std::uint32_t>(layout.grid().height())) {
  SC_HAS_PROCESS(LightingUnit);
  SC_THREAD(run);
}

void LightingUnit::run() {
  for (;;) {
    const Token t = receive(input);
    if (t.kind != TokenKind::FrameEnd) continue;
    lightingPass(*t.frame);
    syncForMemory();
    sc_core::sc_time offset = localOffset();
    end_of_frame_(offset);
    waitForMemoryUntil(offset);
    drainMemory();
    sync();
    t.frame->times.lighting_end = localTime();
    activity_.addWork();
    send(done, t.frame);
  }
}

void LightingUnit::lightingPass(FrameWork& frame) {
  const golden::TileGrid& grid = frame.grid;
  golden::FrameResult& r = frame.result;
  golden::Counters& c = frame.counters;
  r.options.algorithm = algorithm_;
  r.options.tile_size = static_cast<std::uint32_t>(grid.tileSize());
  r.width = frame.frame->width;
  r.height = frame.frame->height;
  r.stencil = golden::StencilBuffer(r.width, r.height);
  r.shadow_mask.assign(std::size_t{r.width} * r.height, 0);
  readDepthBuffer(memory_port, layout_, depth_, depth_scratch_);
  const golden::DepthBuffer& depth = depth_;
  const bool hierarchical = golden::isHierarchical(algorithm_);
  // Which tiles have geometry and which have their shadow term decided by Smin / Smax is
  // known before any stencil arrives: the reads go out lighting.prefetch_tiles tiles ahead
  // of the shading.
  const std::size_t tiles = static_cast<std::size_t>(grid.tileCount());
  const std::uint32_t tile_pixels = layout_.tilePixels();
  covered_.assign(tiles, 0);
  for (std::int32_t tile = 0; tile < grid.tileCount(); ++tile) {
    const golden::PixelRect rect = grid.tileRect(tile % grid.tilesX(), tile / grid.tilesX());
    for (std::int32_t py = rect.y0; py < rect.y1; ++py) {
      for (std::int32_t px = rect.x0; px < rect.x1; ++px) covered_[tile] += depth.at(px, py) < 1.0f;
    }
  }
  auto decided = [&](std::int32_t tile) {
    return hierarchical && frame.hstencil.shadowDecided(tile);
  };
  staged_.resize(tiles * tile_pixels);
  std::uint64_t covered_total = 0;
  readAhead(
      tiles, params_.prefetch_tiles,
      [&](std::size_t i, ItemReads& reads) {
        const auto tile = static_cast<std::int32_t>(i);
        if (decided(tile) || covered_[i] == 0) return;
        reads.add(startRead(mem::TrafficClass::Lighting, layout_.stencilTile(tile),
                            &staged_[i * tile_pixels], tile_pixels));
      },
      [&](std::size_t i) {
        const auto tile = static_cast<std::int32_t>(i);
        shadeTile(frame, tile, decided(tile), covered_[i], &staged_[i * tile_pixels]);
        covered_total += covered_[i];
      });
  spendThroughput(static_cast<std::uint64_t>(grid.tileCount()), params_.tiles_per_clock);
  spendThroughput(covered_total, params_.pixels_per_clock);
  r.counters = c;
}

void LightingUnit::shadeTile(FrameWork& frame, std::int32_t tile, bool decided,
                             std::uint64_t covered, std::uint8_t* stencil) {
  const golden::TileGrid& grid = frame.grid;
  golden::FrameResult& r = frame.result;
  golden::Counters& c = frame.counters;
  const golden::PixelRect rect = grid.tileRect(tile % grid.tilesX(), tile / grid.tilesX());
  if (decided) ++tiles_uniform_;
  if (golden::isHierarchical(algorithm_) && frame.hstencil.uniform(tile)) {
    std::fill_n(stencil, layout_.tilePixels(), frame.hstencil.smin[tile]);
  } else if (!decided && covered > 0) {
    ++tiles_read_;  // its timed read has arrived
  } else {
    // No geometry or a decided shadow term, no per-pixel shading: the stencil is read only
    // for the output image.
    memory_port.peek(layout_.stencilTile(tile), stencil, layout_.tilePixels());
  }
  forEachTileRow(
      grid, tile, [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
        std::memcpy(r.stencil.row(py) + x0, stencil + offset, static_cast<std::size_t>(count));
      });
  for (std::int32_t py = rect.y0; py < rect.y1; ++py) {
    std::uint8_t* mask_row = &r.shadow_mask[static_cast<std::size_t>(py) * r.width];
    if (decided) {
      golden::shadeUniformSpan(depth_.row(py), frame.hstencil.smin[tile], mask_row, rect.x0,
                               rect.x1, c.shadowed_pixels);
    } else {
      golden::shadeSpan(depth_.row(py), r.stencil.row(py), mask_row, rect.x0, rect.x1,
                        c.shadowed_pixels);
    }
  }
  c.lighting_pixels += covered;
  if (!decided) c.lighting_stencil_reads += covered;
  if (decided && covered > 0) ++c.lighting_tiles_uniform;
}

std::vector<mem::Statistic> LightingUnit::statistics() const {
  std::vector<mem::Statistic> s = Unit::statistics();
  s.push_back({"stencil_tiles_read", "tiles", "stencil tiles read for shading",
               static_cast<double>(tiles_read_)});
  s.push_back({"tiles_uniform", "tiles", "tiles whose shadow term Smin / Smax decided",
               static_cast<double>(tiles_uniform_)});
  return s;
}

void LightingUnit::closeFrame() {
  Unit::closeFrame();
  tiles_read_ = tiles_uniform_ = 0;
}

}  // namespace hsvsim::modules
