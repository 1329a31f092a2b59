// Golden model throughput on frame 0 of the built-in default stream (1280x1024, about
// 24.6k shadow-volume triangles): per-pixel stencil operations per second (ns per pixel
// is 1e9 over it), single-threaded, next to Mesa's llvmpipe (through OSMesa, one thread)
// rendering the same frame's depth pre-pass and stencil shadow pass; the same scene at
// other resolutions, with the per-(triangle, tile) classification every algorithm shares
// on its own; and a fill-bound frame.
// Run: build/bench/golden_bench

#include <cstdlib>

#include <benchmark/benchmark.h>

#include "golden/shadow_renderer.h"
#include "golden/tile_traversal.h"
#include "stimuli/procedural_stream.h"
#include "testbench/osmesa_stencil_renderer.h"

namespace {

const hsvsim::golden::Frame& defaultFrame() {
  static const hsvsim::golden::Frame frame = hsvsim::stimuli::makeBenchmarkStream().front();
  return frame;
}

void BM_ShadowPass(benchmark::State& state, hsvsim::golden::Algorithm algorithm) {
  const hsvsim::golden::FrameContext ctx(defaultFrame());
  std::uint64_t pixels = 0, triangles = 0;
  for (auto _ : state) {
    const auto r = hsvsim::golden::renderShadows(ctx, {algorithm, 8});
    pixels += r.counters.shadow_pixels_processed;
    triangles += r.counters.sv_triangles;
    benchmark::DoNotOptimize(r.shadow_mask.data());
  }
  state.counters["stencil_px_per_s"] =
      benchmark::Counter(static_cast<double>(pixels), benchmark::Counter::kIsRate);
  state.counters["sv_triangles"] =
      static_cast<double>(triangles) / static_cast<double>(state.iterations());
}

// The default stream's scene at another resolution (5:4 aspect): pixels grow with the
// area, (triangle, tile) pairs with the perimeter.
hsvsim::golden::Frame benchmarkFrameAtWidth(std::int64_t width) {
  hsvsim::stimuli::ProceduralOptions o = hsvsim::stimuli::benchmarkStreamOptions(0);
  o.width = static_cast<std::uint32_t>(width);
  o.height = o.width * 4 / 5;
  return hsvsim::stimuli::makeProceduralFrame(o);
}

// The shadow pass at the width in the argument.
void BM_ShadowPassAtWidth(benchmark::State& state, hsvsim::golden::Algorithm algorithm) {
  const hsvsim::golden::Frame frame = benchmarkFrameAtWidth(state.range(0));
  const hsvsim::golden::FrameContext ctx(frame);
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    const auto r = hsvsim::golden::renderShadows(ctx, {algorithm, 8});
    pixels += r.counters.shadow_pixels_processed;
    benchmark::DoNotOptimize(r.shadow_mask.data());
  }
  state.counters["pixels"] = static_cast<double>(pixels) / static_cast<double>(state.iterations());
}

// A fill-bound frame: 8 large casters, so that shadow-volume triangles cover many pixels
// each and the per-pixel work dominates (the regime of llvmpipe's quoted fill rate).
const hsvsim::golden::Frame& fillBoundFrame() {
  static const hsvsim::golden::Frame frame = [] {
    hsvsim::stimuli::ProceduralOptions o = hsvsim::stimuli::benchmarkStreamOptions(0);
    o.casters = 8;
    o.caster_sides_max = 6;
    o.caster_radius_scale = 3.0f;
    return hsvsim::stimuli::makeProceduralFrame(o);
  }();
  return frame;
}

void BM_FillBound(benchmark::State& state, hsvsim::golden::Algorithm algorithm) {
  const hsvsim::golden::FrameContext ctx(fillBoundFrame());
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    const auto r = hsvsim::golden::renderShadows(ctx, {algorithm, 8});
    pixels += r.counters.shadow_pixels_processed;
    benchmark::DoNotOptimize(r.shadow_mask.data());
  }
  state.counters["stencil_px_per_s"] =
      benchmark::Counter(static_cast<double>(pixels), benchmark::Counter::kIsRate);
}

void BM_FillBoundLlvmpipe(benchmark::State& state) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  setenv("LP_NUM_THREADS", "0", 1);
  hsvsim::testbench::OsmesaStencilRenderer gl;
  for (auto _ : state) {
    const auto r = gl.render(fillBoundFrame());
    benchmark::DoNotOptimize(r.stencil.data());
  }
}

// The whole frame (depth pre-pass and shadow pass) through llvmpipe, single-threaded.
void BM_Llvmpipe(benchmark::State& state) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  setenv("LP_NUM_THREADS", "0", 1);
  hsvsim::testbench::OsmesaStencilRenderer gl;
  const hsvsim::golden::FrameContext ctx(defaultFrame());
  const auto bf = hsvsim::golden::renderShadows(ctx, {hsvsim::golden::Algorithm::BruteForce, 8});
  for (auto _ : state) {
    const auto r = gl.render(defaultFrame());
    benchmark::DoNotOptimize(r.stencil.data());
  }
  // llvmpipe has no zmin/zmax culling counter; report the pixels BF processes for scale.
  state.counters["bf_stencil_px_per_s"] =
      benchmark::Counter(static_cast<double>(bf.counters.shadow_pixels_processed) *
                             static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

// The per-(triangle, tile) work every algorithm does, at the width in the argument: the
// tile traversal with each pair's coverage and depth relation to the tile's zmin / zmax,
// no per-pixel work. BF adds its pixels to this, H its Stage 1 and Stage 2 bookkeeping and
// the pixels of boundary tiles.
void BM_TileClassification(benchmark::State& state) {
  const hsvsim::golden::Frame frame = benchmarkFrameAtWidth(state.range(0));
  const hsvsim::golden::FrameContext ctx(frame);
  const hsvsim::golden::TileGrid grid(frame.width, frame.height, 8);
  const hsvsim::golden::TileDepthRange range =
      hsvsim::golden::computeTileDepthRange(ctx.depth, grid);
  std::uint64_t pairs = 0;
  for (auto _ : state) {
    std::uint64_t straddling = 0;
    for (const hsvsim::golden::PreparedVolume& v : ctx.volumes) {
      for (const hsvsim::golden::RasterTriangle& t : v.triangles) {
        hsvsim::golden::forEachTouchedTile(grid, t, [&](const hsvsim::golden::TouchedTile& tile) {
          ++pairs;
          straddling += tile.classify(range.zmin[tile.index], range.zmax[tile.index]) ==
                        hsvsim::golden::DepthRelation::Straddles;
        });
      }
    }
    benchmark::DoNotOptimize(straddling);
  }
  state.counters["pairs"] = static_cast<double>(pairs) / static_cast<double>(state.iterations());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}

void BM_FrameSetup(benchmark::State& state) {
  for (auto _ : state) {
    const hsvsim::golden::FrameContext ctx(defaultFrame());
    benchmark::DoNotOptimize(ctx.depth.data().data());
  }
}

BENCHMARK_CAPTURE(BM_ShadowPass, BF, hsvsim::golden::Algorithm::BruteForce)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShadowPass, DB, hsvsim::golden::Algorithm::DepthBounds)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShadowPass, H, hsvsim::golden::Algorithm::Hierarchical)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShadowPass, HDB, hsvsim::golden::Algorithm::HierarchicalBounds)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrameSetup)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TileClassification)
    ->Arg(320)
    ->Arg(640)
    ->Arg(1280)
    ->Arg(2560)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShadowPassAtWidth, BF, hsvsim::golden::Algorithm::BruteForce)
    ->Arg(320)
    ->Arg(640)
    ->Arg(1280)
    ->Arg(2560)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShadowPassAtWidth, H, hsvsim::golden::Algorithm::Hierarchical)
    ->Arg(320)
    ->Arg(640)
    ->Arg(1280)
    ->Arg(2560)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Llvmpipe)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FillBound, BF, hsvsim::golden::Algorithm::BruteForce)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FillBound, H, hsvsim::golden::Algorithm::Hierarchical)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FillBoundLlvmpipe)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
