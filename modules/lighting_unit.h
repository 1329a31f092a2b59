#pragma once
// The lighting pass (paper Section 4.1.2): the shadow term of every pixel covered by
// geometry. H and H+DB take it from Smin / Smax where a tile is uniform and read the
// stencil tile through the stencil cache only where it is not; BF and DB read every tile
// with geometry. Writes the frame's resolved stencil buffer and shadow mask, flushes the
// caches at the end of the frame, and hands the finished frame back.

#include <functional>
#include <memory>

#include <systemc>

#include "golden/algorithm.h"
#include "golden/depth_buffer.h"
#include "modules/frame_layout.h"
#include "modules/pipeline_tokens.h"
#include "modules/unit.h"

namespace hsvsim::modules {

class LightingUnit : public Unit {
 public:
  FifoIn<Token> input{"input"};
  FifoOut<std::shared_ptr<FrameWork>> done{"done"};

  // end_of_frame writes back and drops the caches' lines, advancing the local offset.
  LightingUnit(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
               const FrameLayout& layout, golden::Algorithm algorithm,
               std::function<void(sc_core::sc_time&)> end_of_frame);
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  void run();
  void lightingPass(FrameWork& frame);
  // The shadow term and resolved stencil of one tile from its `stencil` bytes (staged by
  // its timed read, filled here when uniform, or peeked for the output image when the tile
  // has no geometry or Smin / Smax decide its shadow term).
  void shadeTile(FrameWork& frame, std::int32_t tile, bool decided, std::uint64_t covered,
                 std::uint8_t* stencil);

  const config::LightingParams params_;  // lighting.* (docs/configuration.md)
  const FrameLayout& layout_;
  golden::Algorithm algorithm_;
  std::function<void(sc_core::sc_time&)> end_of_frame_;
  std::vector<std::uint8_t> staged_;    // every tile's stencil, in tile order
  std::vector<std::uint64_t> covered_;  // per tile: pixels with geometry
  golden::DepthBuffer depth_;           // read from memory per frame
  std::vector<float> depth_scratch_;
  std::uint64_t tiles_read_ = 0, tiles_uniform_ = 0;
};

}  // namespace hsvsim::modules
