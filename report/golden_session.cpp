#include "report/golden_session.h"

#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "golden/tile_grid.h"
#include "report/exit_code.h"
#include "report/frame_images.h"
#include "report/output_directory.h"
#include "report/run_status.h"
#include "report/stats_writer.h"
#include "report/table_report.h"
#include "stimuli/output_file.h"
#include "stimuli/stream_error.h"
#include "testbench/golden_run.h"
#include "testbench/progress_line.h"

namespace hsvsim::report {

using testbench::AlgorithmRun;
using testbench::FrameSource;
using testbench::GoldenRunner;

int runGoldenSession(const GoldenSessionOptions& o) {
  if (!golden::isSupportedTileSize(o.tile_size)) {
    std::cerr << "hsvsim: --tile-size " << o.tile_size << " is not one of 4, 8, 16, 32\n";
    return kExitUsage;
  }
  if (!(o.z_compression >= 0.0 && o.z_compression < 1.0)) {
    std::cerr << "hsvsim: --z-compression " << o.z_compression << " is outside [0, 1)\n";
    return kExitUsage;
  }
  const auto bounds_test = golden::parseDepthBoundsTest(o.depth_bounds_test);
  if (!bounds_test) {
    std::cerr << "hsvsim: --depth-bounds-test " << o.depth_bounds_test << " is not tile or pixel\n";
    return kExitUsage;
  }
  // The input is opened before the output directory is made, so that a bad
  // --scene or --stream leaves nothing behind.
  std::optional<FrameSource> source;
  try {
    source.emplace(o.input);
  } catch (const config::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  }
  // From here on the output directory says whether the run finished (run_status.h).
  std::optional<RunStatus> status;
  try {
    takeOutputDirectory(o.out_dir, "golden", o.force);
  } catch (const config::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::runtime_error& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
  try {
    stimuli::makeDirectories(o.out_dir);
    status.emplace(o.out_dir, "golden");
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }

  GoldenRunner runner(o.algorithms, o.tile_size, o.z_compression, *bounds_test,
                      source->description());
  testbench::ProgressLine progress(!o.quiet);
  const std::optional<std::uint32_t> frames = source->frameCount();
  std::uint32_t done = 0;
  const testbench::FrameSink sink = [&](const golden::Frame& f, const golden::FrameContext& ctx,
                                        const std::vector<golden::FrameResult>& results) {
    if (o.images) writeFrameImages(o.out_dir, f, ctx.depth, results);
    ++done;
    progress.update(frames ? "frame " + std::to_string(done) + " of " + std::to_string(*frames)
                           : "frame " + std::to_string(done),
                    frames ? static_cast<double>(done) / *frames : 0.0);
  };
  try {
    golden::Frame f;
    while (source->next(f)) runner.addFrame(f, sink);
  } catch (const config::InputError& e) {
    progress.breakLine();
    return status->fail(kExitUsage, e.what());
  } catch (const std::runtime_error& e) {
    progress.breakLine();
    return status->fail(kExitOutput, e.what());
  }
  progress.breakLine();
  if (runner.run().frame_indices.empty()) {
    return status->fail(kExitUsage, source->description() + ": the stream holds no frame");
  }

  const std::string report = formatTable1Report(runner.run());
  try {
    stimuli::writeFileAtomically(o.out_dir + "/report.txt", report);
    stimuli::writeFileAtomically(o.out_dir + "/report.csv", formatTable1Csv(runner.run()));
    stimuli::writeFileAtomically(o.out_dir + "/stats.json", formatStatsJson(runner.run()));
  } catch (const std::runtime_error& e) {
    return status->fail(kExitOutput, e.what());
  }
  std::cout << report;
  if (!runner.run().allMatch()) {
    for (const AlgorithmRun& a : runner.run().algorithms) {
      if (a.first_mismatch.empty()) continue;
      std::cerr << "hsvsim: " << golden::algorithmLabel(a.algorithm)
                << " differs from BF, first at " << a.first_mismatch << "\n";
    }
    return status->complete(kExitMismatch);
  }
  return status->complete(kExitOk);
}

}  // namespace hsvsim::report
