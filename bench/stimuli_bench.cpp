// Stream generation: one frame of powerplant and of sponza (posing, shadow-volume
// construction, transformation to clip space and depth bounds), models loaded beforehand.
// Run: build/bench/stimuli_bench

#include <benchmark/benchmark.h>

#include "stimuli/walkthrough.h"

namespace {

void BM_GenerateFrame(benchmark::State& state, const char* scene) {
  const hsvsim::stimuli::Walkthrough walk(hsvsim::stimuli::resolveScene(scene));
  std::size_t sv = 0, occluders = 0;
  for (auto _ : state) {
    const hsvsim::golden::Frame f = walk.frame(0);
    sv = 0;
    for (const auto& v : f.volumes) sv += v.triangles.size();
    occluders = f.occluders.size();
    benchmark::DoNotOptimize(f.volumes.data());
  }
  state.counters["sv_triangles"] = static_cast<double>(sv);
  state.counters["occluder_triangles"] = static_cast<double>(occluders);
  state.counters["sv_triangles_per_s"] =
      benchmark::Counter(static_cast<double>(sv) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_GenerateFrame, powerplant, "powerplant")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GenerateFrame, sponza, "sponza")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GenerateFrame, knights, "knights")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
