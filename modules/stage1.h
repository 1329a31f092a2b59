#pragma once
// Stage 1 (paper Sections 3.2.1, 5, Appendix A): at BSV it locks a PSV buffer (stalling
// while none is free); for each triangle the low-resolution rasterizer visits the tiles,
// the early occlusion test relates the triangle to each tile's zmin / zmax, and the tile
// classifier updates the tile's PSV entry through the PSV cache (boundary bit, sample-point
// stencil); a clear block of entries (32x32 pixels by default) is cleared on its first touch in a
// volume (clear bits on chip). The rasterizer collects a set-up triangle's tiles before the
// classifier works on them, so the triangle's clears go out first and then the loads of its
// PSV lines, up to stage1.prefetch_lines ahead of the classifier. Each triangle then goes to the
// delay-stream controller, and at ESV the end of the volume's classification; BSV and ESV go to
// Stage 2 directly. With the 2x2 shared sample point (stage1.shared_sample) four tiles share one
// entry and one sample point (golden/shared_sample.h).

#include <systemc>

#include "golden/shared_sample.h"
#include "modules/delay_stream.h"
#include "modules/frame_layout.h"
#include "modules/pipeline_tokens.h"
#include "modules/psv_buffer_pool.h"
#include "modules/psv_line_buffer.h"
#include "modules/unit.h"
#include "modules/unit_coverage.h"

namespace hsvsim::modules {

// Stage 1's deliberate bug (tlm/fault.h).
inline constexpr mem::FaultInfo kStage1LosesBoundary{
    "stage1-loses-boundary", 8,
    "Stage 1 leaves a tile's boundary bit clear where the triangle makes it a boundary tile"};

class Stage1 : public Unit {
 public:
  FifoIn<Token> input{"input"};
  FifoOut<Token> markers{"markers"};  // BSV / ESV / frame markers to Stage 2
  ControlPort stream_port;            // to the delay-stream controller's writer
  ControlPort pool_port;              // to the PSV pool's lock register

  // The pool's line interlock is used when approximately timed (psv_pool.h).
  Stage1(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
         const FrameLayout& layout, bool depth_bounds, PsvBufferPool& pool,
         mem::ArmedFault fault = nullptr);
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

  // For waveforms: the volume being classified (-1 between volumes) and the (volume, tile)
  // pairs classified so far, by outcome.
  const int& currentVolume() const { return volume_; }
  const std::uint64_t& tilesBoundary() const { return tiles_boundary_; }
  const std::uint64_t& tilesLit() const { return tiles_lit_; }
  const std::uint64_t& tilesShadow() const { return tiles_shadow_; }

 private:
  // One (triangle, tile) pair between the traversal and its PSV update.
  struct PendingPair {
    std::int32_t tile;
    golden::PixelRect rect;
    golden::RectCoverage coverage;
    golden::DepthRelation relation;  // of the triangle to the tile's depth range
    bool rejected;                   // by the depth bounds
  };

  void run();
  void beginVolume(const Token& t);
  void classifyTriangle(const Token& t);
  // The low-resolution traversal of one set-up triangle: fills pending_ and order_ (the
  // pairs in PSV layout order); returns the pairs visited.
  std::uint64_t collectPairs(FrameWork& frame, const golden::PreparedVolume& pv,
                             const golden::RasterTriangle& tri);
  // The tile classifier on one pair: updates the tile's PSV entry (at entry_address) and
  // records the visit for Stage 2 in `entry`.
  void classifyPair(FrameWork& frame, const VolumeWork& v, std::uint32_t piece,
                    const PendingPair& pair, std::uint64_t entry_address, RingEntry& entry);
  void endVolume(const Token& t);
  // The functional coverage of a classified pair (modules/unit_coverage.h).
  void coverCase(Stage1Case c, golden::StencilMethod method) const;
  static void coverSharedSample(bool complete, const golden::SharedCorner& corner);
  // Before the pairs of one set-up triangle are classified: clears the clear blocks they
  // touch first in the volume (in PSV buffer `buffer`, at buffer_address), then plans the
  // loads of their PSV lines, which may go out ahead once no clear can change them.
  void clearBlocksAndPlanLines(std::uint32_t buffer, std::uint64_t buffer_address,
                               golden::Counters& c);
  // Writes a register of the delay-stream controller, waiting while the ring is full;
  // returns the bytes that went into the ring.
  std::uint32_t writeToStream(std::uint64_t address, std::vector<std::uint8_t>& bytes,
                              DelayStreamExtension& x);

  const config::Stage1Params params_;  // stage1.* (docs/configuration.md)
  const FrameLayout& layout_;
  bool depth_bounds_;
  bool shared_;                        // the 2x2 shared sample point
  golden::SharedSampleGroups groups_;  // its groups' depth ranges, on chip
  PsvLineBuffer psv_line_;
  PsvBufferPool& pool_;
  std::vector<std::uint8_t> clear_bits_;  // per clear block, for the current volume
  std::vector<std::int32_t> cleared_blocks_;
  std::vector<std::uint8_t> cleared_block_;  // the entries of a cleared block
  PsvLineBuffer instrumentation_line_;       // reads lines without time, for the counters
  std::vector<std::uint8_t> touched_;        // tiles the current volume touched (instrumentation)
  std::vector<std::int32_t> touched_list_;
  std::vector<std::uint8_t> bytes_;
  std::vector<PendingPair> pending_;
  std::vector<std::uint64_t> order_;  // pending_ in PSV layout order, as sort keys
  std::uint64_t pairs_ = 0;
  int volume_ = -1;
  std::uint64_t tiles_boundary_ = 0, tiles_lit_ = 0, tiles_shadow_ = 0;
  mem::FaultTrigger lost_boundary_;
  std::size_t tile_size_column_;  // in the coverage's stage1.case_x_tile_size
};

}  // namespace hsvsim::modules
