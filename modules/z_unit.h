#pragma once
// The Z unit: the depth pre-pass over a frame's occluders (golden rasterization, LESS,
// float32), the depth buffer written to memory tile by tile at the compressed size, and
// zmin / zmax per tile kept on chip for Stage 1 and Stage 2. Passes the frame's volumes
// on to setup once the depth is complete.

#include <systemc>

#include "modules/frame_layout.h"
#include "modules/pipeline_tokens.h"
#include "modules/unit.h"

namespace hsvsim::modules {

class ZUnit : public Unit {
 public:
  FifoIn<Token> input{"input"};
  FifoOut<Token> output{"output"};

  ZUnit(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
        const FrameLayout& layout);

  // Bytes of one tile's depth at the configured compression.
  std::uint32_t compressedTileBytes() const { return compressed_tile_bytes_; }
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  void run();
  void depthPrepass(FrameWork& frame);

  const config::ZParams params_;  // z.* (docs/configuration.md)
  const FrameLayout& layout_;
  std::uint32_t compressed_tile_bytes_;
  std::vector<float> tiled_;  // a row of tiles in memory layout, before it is written
  std::uint64_t pixels_tested_ = 0, pixels_written_ = 0;
};

}  // namespace hsvsim::modules
