#pragma once
// Stage 2 (paper Sections 4.1, 4.3.1, 4.3.2, Appendix A). For BF and DB it takes triangles
// from setup and rasterizes every (triangle, tile) pair zmin / zmax (and for DB the depth
// bounds) cannot reject. For H and H+DB it takes each volume's triangles from the delay
// stream (asking the controller for each in turn) once Stage 1 has classified the volume,
// and keeps the hierarchical stencil on
// chip: the FS bit per tile (set from Smin at the tile's `first` touch), Smin / Smax (8-bit,
// or the 1-bit shadow encoding of Section 5.1), per-pixel work only in boundary tiles, and
// fully shadowed tiles taken from the PSV stencil. When the delay stream overflows it
// starts early, treats every tile as boundary until the classification is complete, and
// then takes tiles found fully in shadow from the PSV stencil (Section 4.3.1). Per-pixel
// work reads and writes each tile's stencil through the stencil cache and its depth
// through the Z cache.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <systemc>

#include "golden/algorithm.h"
#include "golden/stencil_rasterizer.h"
#include "modules/delay_stream.h"
#include "modules/frame_layout.h"
#include "modules/pipeline_tokens.h"
#include "modules/psv_buffer_pool.h"
#include "modules/psv_line_buffer.h"
#include "modules/tile_decider.h"
#include "modules/tile_fetch_queue.h"
#include "modules/unit.h"
#include "modules/unit_coverage.h"

namespace hsvsim::modules {

// Stage 2's deliberate bugs (tlm/fault.h).
inline constexpr mem::FaultInfo kStage2SkipsTile{
    "stage2-skips-tile", 8, "Stage 2 skips a tile that needs per-pixel work (not fully shadowed)"};
inline constexpr mem::FaultInfo kFullShadowTooOften{
    "fs-too-often", 4, "Stage 2 sets a tile's FS bit at a volume's first visit although Smin is 0"};
inline constexpr mem::FaultInfo kSminSmaxStale{
    "smin-smax-stale", 4,
    "Stage 2 writes a tile back after per-pixel work without updating its Smin / Smax"};

class Stage2 : public Unit {
 public:
  FifoIn<Token> input{"input"};  // from Stage 1 (H, H+DB) or setup (BF, DB)
  FifoOut<Token> output{"output"};
  // H and H+DB only (null for BF and DB): to the delay-stream controller's reader and the
  // PSV pool's release register.
  std::unique_ptr<ControlPort> stream_port, pool_port;

  // What a unit cannot work without it takes by reference; the pool (its line interlock) is
  // what H and H+DB add, so it is a pointer: given for H and H+DB, null for BF and DB.
  // `decider`: who decides H's and H+DB's pairs (tile_decider.h); null: the stage's own
  // functional twin.
  Stage2(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
         const FrameLayout& layout, golden::Algorithm algorithm, PsvBufferPool* pool,
         mem::ArmedFault fault = nullptr, TileDecider* decider = nullptr);
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

  // For waveforms: the volume being rasterized (-1 between volumes), tiles skipped by FS.
  const int& currentVolume() const { return volume_; }
  const std::uint64_t& tilesFsSkipped() const { return fs_skipped_; }

 private:
  void run();
  void beginFrame();
  // BF and DB: the triangle per pixel in every tile zmin / zmax (and DB's bounds) leave.
  void rasterizeWithoutStage1(const Token& t);
  // Whether the pixel work of a selected tile reads the tile's depth from memory: always
  // with stage2.depth_reads=all; with `undecided` unless zmin / zmax decide the depth test
  // of every pixel the triangle covers there and, with depth bounds, the tile's depth range
  // lies within the volume's bounds.
  bool needsDepth(const FrameWork& frame, const golden::PreparedVolume& volume,
                  std::int32_t tile) const;
  // H and H+DB: the volume begun by `begin`, its triangles read back from the delay stream.
  void readVolumeFromDelayStream(const Token& begin);
  // The volume's next entry from the delay-stream controller; false at the volume's end.
  bool readEntry(VolumeWork& volume, DelayStreamExtension& x, const std::string& waiting_for);
  void hierarchicalTriangle(FrameWork& frame, VolumeWork& volume, const RingEntry& entry,
                            bool classified);
  // The visits [begin, end) of one set-up triangle against their PSV entries, whose lines
  // load ahead (stage2.prefetch_lines): selects the tiles that need per-pixel work.
  void examinePairs(FrameWork& frame, const VolumeWork& volume, const RingEntry& entry,
                    std::size_t begin, std::size_t end, bool classified);
  // One visit against its PSV entry `e`: clears the `first` bit (and takes the FS bit),
  // takes Smin / Smax from a shadow tile's PSV stencil, or selects the tile.
  void examinePair(FrameWork& frame, const golden::PreparedVolume& volume, const PairVisit& visit,
                   std::uint8_t* e, bool classified, std::uint32_t triangle);
  // BF and DB: the trace rows of the tiles a set-up triangle rasterizes per pixel.
  void traceTiles(const golden::PreparedVolume& volume, const std::vector<std::int32_t>& tiles,
                  std::uint32_t triangle) const;
  // The path a pair of input triangle `triangle` took: its coverage, and its trace row.
  void pathTaken(Stage2Path path, const golden::PreparedVolume& volume, std::int32_t tile,
                 std::uint32_t triangle);
  void endVolume(const Token& t);
  // The decider's answers, the time a clocked one takes counted as the stage's compute. A
  // clocked one (the RTL) is checked against the TLM twin's arithmetic on the same inputs;
  // `where` names the pair or tile for the report of the first disagreement.
  // (A callable, not a std::function: it is built for every pair and called only on a
  // disagreement.)
  template <typename Where>
  TileDecision decide(const TileDecisionInputs& in, const Where& where);
  template <typename Where>
  MinMax encodeMinMax(std::uint8_t lo, std::uint8_t hi, const Where& where);
  // A tile of a frame's volume, for a report.
  std::string placeOf(const FrameWork& frame, std::uint32_t volume, std::int32_t tile) const;
  // Sets a tile's Smin / Smax to one value (encoded) and its FS bit.
  void assignUniform(FrameWork& frame, std::int32_t tile, const MinMax& encoded);
  // Smin / Smax of a tile from its staged stencil values, after per-pixel work.
  void updateMinMax(FrameWork& frame, std::int32_t tile);
  // The per-pixel work of one triangle over the selected tiles.
  void rasterizeSelected(FrameWork& frame, const golden::RasterTriangle& t,
                         const golden::PreparedVolume& volume);
  // The same over `tiles`, whose fetches are the next ones queued: each tile is staged when
  // its reads have arrived, worked on, and written back if it changed.
  void rasterizeTiles(FrameWork& frame, const golden::RasterTriangle& t,
                      const golden::PreparedVolume& volume, const std::vector<std::int32_t>& tiles);
  // BF and DB: a triangle's tile selection, made ahead of its pixel work, with its fetches
  // queued.
  void planTriangle(const Token& t);
  void planAhead();
  Token nextToken();
  template <typename Fn>
  void forEachSelectedTile(Fn&& fn) const;

  const config::Stage2Params params_;  // stage2.* (docs/configuration.md)
  const FrameLayout& layout_;
  golden::Algorithm algorithm_;
  PsvBufferPool* pool_;
  FunctionalTileDecider own_decider_;
  TileDecider* decider_;
  std::uint32_t depth_tile_bytes_;
  golden::DepthBuffer depth_;      // the depth values, read from memory per frame
  golden::StencilBuffer stencil_;  // staging for the tiles being rasterized
  golden::TileSelection selection_;
  std::vector<std::uint8_t> tile_bytes_, staged_;  // one tile; the staged tiles as read
  std::vector<std::int32_t> tiles_;                // the selected tiles, in order
  TileFetchQueue fetches_;
  struct PlannedPiece {
    std::uint32_t piece;
    std::uint64_t pairs;
    std::vector<std::int32_t> tiles;
  };
  struct PlannedTriangle {
    Token token;
    std::vector<PlannedPiece> pieces;
  };
  std::deque<PlannedTriangle> planned_;  // BF and DB: selected, fetches queued
  std::optional<Token> pending_;         // a token read ahead that is not a triangle
  std::vector<std::uint8_t> clear_;      // a cleared stencil buffer, for the fast clear
  std::vector<float> depth_scratch_;
  std::vector<std::uint8_t> forced_;  // tiles rasterized per pixel before classification ended
  std::vector<std::int32_t> forced_list_;
  PsvLineBuffer psv_line_;
  std::vector<std::uint8_t> ring_bytes_;
  std::uint64_t volumes_overflowed_ = 0, pairs_before_classification_ = 0;
  std::uint64_t tiles_read_ = 0, tiles_written_ = 0, pairs_ = 0, fs_skipped_ = 0;
  int volume_ = -1;
  mem::FaultTrigger skipped_tile_, fs_too_often_, stale_min_max_;
};

}  // namespace hsvsim::modules
