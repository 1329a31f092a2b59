#include "modules/z_unit.h"

#include <cstring>

namespace hsvsim::hw {

ZUnit::ZUnit(const sc_core::sc_module_name& name, const PipelineConfig& config,
             const FrameLayout& layout)
    : Unit(name, config, config.z_outstanding),
      layout_(layout),
      compressed_tile_bytes_(compressedDepthTileBytes(layout.tilePixels(), config.z_compression)) {
  SC_HAS_PROCESS(ZUnit);
  SC_THREAD(run);
}

void ZUnit::run() {
  for (;;) {
    Token t = receive(input);
    if (t.kind == TokenKind::FrameBegin) {
      t.frame->times.begin = localTime();
      depthPrepass(*t.frame);
      t.frame->times.prepass_end = localTime();
      activity_.addWork();
    }
    send(output, t);
  }
}

void ZUnit::depthPrepass(FrameWork& work) {
  const golden::Frame& frame = *work.frame;
  golden::DepthPrepassCounters counters;
  const golden::DepthBuffer depth = golden::renderDepthPrepass(frame, &counters);
  pixels_tested_ += counters.pixels_tested;
  pixels_written_ += counters.pixels_written;
  work.counters.occluder_triangles = frame.occluders.size();
  spendThroughput(counters.pixels_tested, config_.z_pixels_per_clock);

  // The depth values go to memory in its tiled layout (the compression is modelled in the
  // bytes each timed write carries, not in the data: docs/hardware.md).
  const golden::TileGrid& grid = work.grid;
  tiled_.assign(std::size_t{layout_.tilePixels()} * grid.tileCount(), 1.0f);
  for (std::int32_t tile = 0; tile < grid.tileCount(); ++tile) {
    float* values = &tiled_[std::size_t{layout_.tilePixels()} * tile];
    forEachTileRow(grid, tile,
                   [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
                     std::memcpy(values + offset, depth.row(py) + x0,
                                 sizeof(float) * static_cast<std::size_t>(count));
                   });
  }
  memory_port.poke(layout_.depthRegion(), tiled_.data(),
                   static_cast<std::uint32_t>(tiled_.size() * sizeof(float)));
  for (std::int32_t tile = 0; tile < grid.tileCount(); ++tile) {
    write(mem::TrafficClass::DepthPrepass, layout_.depthTile(tile),
          &tiled_[std::size_t{layout_.tilePixels()} * tile], compressed_tile_bytes_);
  }
  work.tile_depth = golden::computeTileDepthRange(depth, grid);
  drainMemory();
}

std::vector<mem::Statistic> ZUnit::statistics() const {
  std::vector<mem::Statistic> s = Unit::statistics();
  s.push_back({"pixels_tested", "pixels", "occluder pixels depth-tested in the pre-pass",
               static_cast<double>(pixels_tested_)});
  s.push_back({"pixels_written", "pixels", "occluder pixels that passed LESS and were written",
               static_cast<double>(pixels_written_)});
  s.push_back({"compressed_tile_bytes", "bytes", "bytes of one tile's depth in memory traffic",
               static_cast<double>(compressed_tile_bytes_)});
  return s;
}

}  // namespace hsvsim::hw
