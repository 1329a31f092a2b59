#include "modules/z_unit.h"

#include <cstring>

namespace hsvsim::modules {

ZUnit::ZUnit(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
             const FrameLayout& layout)
    : Unit(name, config, config.z.outstanding),
      params_(config.z),
      layout_(layout),
      compressed_tile_bytes_(compressedDepthTileBytes(layout.tilePixels(), config.z.compression)) {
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
  spendThroughput(counters.pixels_tested, params_.pixels_per_clock);

  // The depth values go to memory in its tiled layout, a row of tiles at a time (the
  // compression is modelled in the bytes each timed write carries, not in the data:
  // docs/hardware.md).
  const golden::TileGrid& grid = work.grid;
  const std::size_t tile_pixels = layout_.tilePixels();
  for (std::int32_t ty = 0; ty < grid.tilesY(); ++ty) {
    const std::int32_t first = ty * grid.tilesX();
    tiled_.assign(tile_pixels * static_cast<std::size_t>(grid.tilesX()), 1.0f);
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      float* values = &tiled_[tile_pixels * static_cast<std::size_t>(tx)];
      forEachTileRow(
          grid, first + tx,
          [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
            std::memcpy(values + offset, depth.row(py) + x0,
                        sizeof(float) * static_cast<std::size_t>(count));
          });
    }
    memory_port.poke(layout_.depthTile(first), tiled_.data(),
                     static_cast<std::uint32_t>(tiled_.size() * sizeof(float)));
    for (std::int32_t tx = 0; tx < grid.tilesX(); ++tx) {
      write(mem::TrafficClass::DepthPrepass, layout_.depthTile(first + tx),
            &tiled_[tile_pixels * static_cast<std::size_t>(tx)], compressed_tile_bytes_);
    }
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
               static_cast<double>(compressed_tile_bytes_), mem::StatisticKind::Constant});
  return s;
}

void ZUnit::closeFrame() {
  Unit::closeFrame();
  pixels_tested_ = pixels_written_ = 0;
}

}  // namespace hsvsim::modules
