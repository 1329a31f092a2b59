// Whole-run benchmark of the TLM model against the golden model (docs/performance.md): the
// same frames through golden renderShadows and through the TLM pipeline for one algorithm,
// in one process, single-threaded. Prints wall times, their ratio, the simulated pixels
// per wall-clock second and the kernel's delta cycles (every timed step is one too). One
// SystemC elaboration per process: run it once per algorithm.
//
//   pipeline_bench SCENE ALGORITHM [FIRST [LAST [lt|at]]]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <systemc>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "stimuli/walkthrough.h"
#include "testbench/tlm_run.h"

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int sc_main(int argc, char** argv) {
  using namespace hsvsim;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SCENE bf|db|h|hdb [FIRST [LAST [lt|at]]]\n", argv[0]);
    return 2;
  }
  const auto algorithm = golden::parseAlgorithm(argv[2]);
  if (!algorithm) {
    std::fprintf(stderr, "unknown algorithm %s\n", argv[2]);
    return 2;
  }
  const stimuli::Walkthrough walk(stimuli::resolveScene(argv[1]));
  const std::uint32_t first = argc > 3 ? static_cast<std::uint32_t>(std::atoi(argv[3])) : 0;
  const std::uint32_t last =
      argc > 4 ? static_cast<std::uint32_t>(std::atoi(argv[4])) : walk.frameCount() - 1;
  std::vector<golden::Frame> frames;
  for (std::uint32_t i = first; i <= last; ++i) frames.push_back(walk.frame(i));

  config::PipelineConfig config;
  const std::string timing = argc > 5 ? argv[5] : "lt";
  const auto mode = config::timingModeNamed(timing);
  if (!mode) {
    std::fprintf(stderr, "unknown timing mode %s\n", timing.c_str());
    return 2;
  }
  config.pipeline.timing = *mode;
  auto start = std::chrono::steady_clock::now();
  std::uint64_t golden_pixels = 0;
  for (const golden::Frame& f : frames) {
    const golden::FrameContext ctx(f);
    golden_pixels += golden::renderShadows(ctx, goldenOptions(config, *algorithm))
                         .counters.shadow_pixels_processed;
  }
  const double golden_s = seconds(start);

  start = std::chrono::steady_clock::now();
  const testbench::TlmRun run = testbench::runTlmModel(frames, {*algorithm}, config);
  const double tlm_s = seconds(start);
  if (!run.completed) {
    std::fprintf(stderr, "the model stopped: %s\n", run.failure.c_str());
    return 1;
  }
  std::uint64_t pixels = 0, overflows = 0;
  double simulated_s = 0;
  for (const testbench::TlmFrame& f : run.algorithms[0].frames) {
    pixels += f.counters.shadow_pixels_processed;
    overflows += f.volumes_overflowed;
    simulated_s += (f.times.lighting_end - f.times.begin).to_seconds();
  }
  std::printf(
      "scene %s, %s, %s, frames %u..%u at %ux%u: golden %.3f s, TLM %.3f s, TLM / golden %.2f; "
      "%.1f M simulated shadow-pass pixels per second; simulated %.3f ms per frame; %.2f M "
      "delta cycles per frame; pixels %s golden (%llu delay-stream overflows)\n",
      argv[1], argv[2], timing.c_str(), first, last, frames[0].width, frames[0].height, golden_s,
      tlm_s, tlm_s / golden_s, static_cast<double>(pixels) / tlm_s / 1e6,
      simulated_s * 1e3 / static_cast<double>(frames.size()),
      static_cast<double>(sc_core::sc_delta_count()) / 1e6 / static_cast<double>(frames.size()),
      pixels == golden_pixels ? "equal to" : "differ from",
      static_cast<unsigned long long>(overflows));
  return 0;
}
