#pragma once
// Parameters of the hardware units (docs/configuration.md): clocks,
// throughputs, FIFO depths, the tile size, the hierarchical-stencil encoding, plus the
// memory system's keys. Defaults model the paper's setup and era (docs/hardware.md).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "config/memory_config.h"
#include "config/timing_mode.h"
#include "golden/depth_bounds_test.h"
#include "golden/shadow_renderer.h"
#include "golden/tile_grid.h"

namespace hsvsim::config {

// Which (triangle, tile) pairs of Stage 2 read the tile's depth (stage2.depth_reads): all it
// rasterizes, or only those whose per-pixel test zmin / zmax leave undecided.
enum class DepthReads : std::uint8_t { All, Undecided };
inline constexpr std::array<std::string_view, 2> kDepthReadsNames{"all", "undecided"};

// The keys of each section, one struct a section, so that a unit is given the part of the
// configuration it reads. The defaults model the paper's setup and era (docs/hardware.md).

// pipeline.*: what every unit shares.
struct PipelineParams {
  double clock_mhz = 412.0;       // core clock of the units (Radeon 9800 XT)
  std::uint32_t fifo_depth = 16;  // entries of each FIFO between units
  double quantum_ns = 100.0;      // temporal-decoupling quantum (docs/performance.md)
  double watchdog_us = 100000.0;  // simulated time without progress that fails a run
  TimingMode timing = TimingMode::LooselyTimed;
  bool protocol_checks = false;  // the base-protocol checker on every binding
};

// frame.*
struct FrameParams {
  std::uint32_t tile_size = 8;
};

// setup.*
struct SetupParams {
  std::uint32_t cycles_per_triangle = 1;
};

// z.*: the depth pre-pass. <unit>.outstanding: the memory requests a unit keeps in flight
// (docs/hardware.md).
struct ZParams {
  std::uint32_t pixels_per_clock = 8;
  std::uint32_t outstanding = 16;
  double compression = 0.5;  // fraction of Z traffic lossless compression saves
};

// stage1.*
struct Stage1Params {
  std::uint32_t tiles_per_clock = 1;
  std::uint32_t outstanding = 16;
  std::uint32_t prefetch_lines = 4;  // PSV lines loaded ahead of their use
  std::uint32_t clear_block_pixels = golden::kDefaultClearBlockPixels;
  bool shared_sample = false;  // four tiles in a 2x2 group share one sample (Section 5.1)
};

// delay_stream.*
struct DelayStreamParams {
  std::uint32_t outstanding = 16;
  std::uint32_t history_entries = golden::VertexHistory::kDefaultEntries;  // vertices
};

// stage2.*
struct Stage2Params {
  std::uint32_t tiles_per_clock = 1;
  std::uint32_t pixels_per_clock = 16;
  std::uint32_t outstanding = 16;
  std::uint32_t prefetch_tiles = 8;  // tiles whose reads go out ahead of their use
  std::uint32_t prefetch_lines = 4;  // PSV lines loaded ahead of their use
  std::uint32_t smin_smax_bits = 8;  // 8, or 1 for the shadow-only encoding of Section 5.1
  golden::DepthBoundsTest depth_bounds_test = golden::DepthBoundsTest::Tile;  // DB's test
  DepthReads depth_reads = DepthReads::All;
};

// lighting.*
struct LightingParams {
  std::uint32_t tiles_per_clock = 1;
  std::uint32_t pixels_per_clock = 8;
  std::uint32_t outstanding = 16;
  std::uint32_t prefetch_tiles = 8;
};

// rtl.*: which units run as their RTL twin under rtl/ (docs/rtl.md); `all` selects every one.
struct RtlParams {
  bool all = false;
  bool psv_pool = false;
  bool stage2_decide = false;
  bool delay_stream = false;

  bool psvPool() const { return all || psv_pool; }
  bool delayStream() const { return all || delay_stream; }
  bool stage2Decide() const { return all || stage2_decide; }
  bool any() const { return psvPool() || delayStream() || stage2Decide(); }
};

struct PipelineConfig {
  PipelineParams pipeline;
  FrameParams frame;
  SetupParams setup;
  ZParams z;
  Stage1Params stage1;
  DelayStreamParams delay_stream;
  Stage2Params stage2;
  LightingParams lighting;
  MemoryConfig memory;
  RtlParams rtl;

  // Bytes one PSV-cache access moves: Stage 1's and Stage 2's line register.
  std::uint32_t psvLineBytes() const { return memory.caches.psv.line_bytes; }
};

// The caches' sizes summed: every pipeline of a run allocates its caches whole, so three of
// 64 MiB with four algorithms took 1.16 GB (docs/limits.md).
inline constexpr std::uint64_t kMaxTotalCacheBytes = 64ull << 20;

// Reads a configuration document by the parameter table (config/parameter_table.h): the
// DRAM preset first, then every other key over it. Throws config::ConfigError naming the key
// on unknown keys, keys that moved, wrong types, out-of-range values and broken rules
// between keys.
PipelineConfig loadPipelineConfig(const nlohmann::json& document);

// Throws config::ConfigError, as loadPipelineConfig would, unless `key` names a parameter and
// `value` is of its type and in its range; the rules between keys need the whole
// configuration and wait for loadPipelineConfig. For inputs that give a key apart from a
// configuration (a sweep spec's set and axes), checked before any point is run.
void checkParameterValue(const std::string& key, const nlohmann::json& value);

// Every parameter's value, as a document loadPipelineConfig reads back to `config`.
nlohmann::json dumpPipelineConfig(const PipelineConfig& config);

// The golden model's options that check a run of this configuration with one algorithm.
inline golden::RenderOptions goldenOptions(const PipelineConfig& config,
                                           golden::Algorithm algorithm) {
  return {algorithm, config.frame.tile_size, config.stage1.clear_block_pixels,
          config.stage2.depth_bounds_test, config.delay_stream.history_entries};
}

}  // namespace hsvsim::config
