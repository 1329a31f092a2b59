#include "testbench/run_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "golden/depth_bounds_precondition.h"
#include "golden/frame_context.h"
#include "modules/pipeline_config.h"
#include "stimuli/stream_error.h"
#include "testbench/config_command.h"
#include "testbench/exit_code.h"
#include "testbench/frame_images.h"
#include "testbench/output_file.h"
#include "testbench/run_status.h"
#include "testbench/scoreboard.h"
#include "testbench/tlm_report.h"
#include "testbench/tlm_run.h"

namespace hsvsim::testbench {
namespace {

// The first counter that differs, as "frame 3: shadow_pixels_processed 10 vs 12".
std::string counterDifference(const golden::Frame& frame, golden::Counters expected,
                              golden::Counters actual) {
  std::vector<std::uint64_t> values;
  golden::forEachCounter(actual, [&](const char*, golden::CounterUnit, const char*,
                                     std::uint64_t& v) { values.push_back(v); });
  std::string found;
  std::size_t i = 0;
  golden::forEachCounter(
      expected, [&](const char* name, golden::CounterUnit, const char*, std::uint64_t& v) {
        if (found.empty() && values[i] != v) {
          found = "frame " + std::to_string(frame.index) + ": " + name + " golden " +
                  std::to_string(v) + ", model " + std::to_string(values[i]);
        }
        ++i;
      });
  return found;
}

// DB and H+DB match golden's DB and H+DB on any stream, but differ from BF where a volume
// breaks DB's precondition: say so once, naming the first such volume.
void warnOfDepthBoundsViolations(const std::vector<golden::Frame>& frames,
                                 const std::vector<golden::Algorithm>& algorithms) {
  if (std::none_of(algorithms.begin(), algorithms.end(), golden::usesDepthBounds)) return;
  std::size_t breaking = 0;
  std::string first;
  for (const golden::Frame& f : frames) {
    if (const auto why = golden::firstDepthBoundsViolation(f)) {
      if (breaking++ == 0) first = "frame " + std::to_string(f.index) + ": " + *why;
    }
  }
  if (breaking == 0) return;
  std::cerr << "hsvsim: warning: " << first << "; " << breaking
            << " frame(s) break DB's precondition (docs/golden.md), where DB and H+DB "
               "differ from BF\n";
}

// "frame i of N" (frames every algorithm has finished) with elapsed and estimated
// remaining time on stderr, rewritten in place; only when stderr is a terminal.
class Progress {
 public:
  Progress(std::size_t frames, std::size_t algorithms, bool enabled)
      : frames_(frames),
        algorithms_(algorithms),
        enabled_(enabled && ::isatty(2)),
        start_(std::chrono::steady_clock::now()) {}
  void frameDone() {
    ++done_;
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t total = frames_ * algorithms_;
    const double left = elapsed * static_cast<double>(total - done_) / static_cast<double>(done_);
    std::fprintf(stderr, "\rhsvsim: frame %zu of %zu, %.1f s elapsed, about %.1f s left  ",
                 done_ / algorithms_, frames_, elapsed, left);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && done_ > 0) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t frames_, algorithms_, done_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

int runTlmCommand(const RunCommandOptions& o) {
  hw::PipelineConfig config;
  try {
    config = loadConfiguration(o.config_file, o.settings);
  } catch (const mem::ConfigError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  }
  WaveOptions waves;
  waves.vcd = o.vcd;
  if (!o.vcd_sample.empty()) {
    try {
      waves.sample = parseTime(o.vcd_sample, "--vcd-sample");
    } catch (const std::invalid_argument& e) {
      std::cerr << "hsvsim: " << e.what() << "\n";
      return kExitUsage;
    }
    if (waves.sample < sc_core::sc_time(1, sc_core::SC_NS)) {
      std::cerr << "hsvsim: --vcd-sample " << o.vcd_sample << ": must be at least 1ns\n";
      return kExitUsage;
    }
  }
  if (!o.vcd_window.empty()) {
    if (o.vcd.empty()) {
      std::cerr << "hsvsim: --vcd-window needs --vcd\n";
      return kExitUsage;
    }
    try {
      waves.window = parseTimeWindow(o.vcd_window);
    } catch (const std::invalid_argument& e) {
      std::cerr << "hsvsim: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  // Every input is read before any output is made.
  std::vector<golden::Frame> frames;
  std::string description;
  try {
    FrameSource source(o.input);
    description = source.description();
    golden::Frame f;
    while (source.next(f)) frames.push_back(std::move(f));
  } catch (const stimuli::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  }
  if (frames.empty()) {
    std::cerr << "hsvsim: " << description << ": the stream holds no frame\n";
    return kExitUsage;
  }
  // Scenes keep DB's precondition by construction (scene_test); streams may not.
  if (!o.input.stream.empty()) warnOfDepthBoundsViolations(frames, o.algorithms);
  if (o.has_vcd_frames) {
    // Frame indices as the input numbers them, to positions in the run.
    std::optional<std::size_t> first, last;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (frames[i].index == o.vcd_frames.first) first = i;
      if (frames[i].index == o.vcd_frames.last) last = i;
    }
    if (o.vcd.empty() || waves.window || !first || !last || *last < *first) {
      std::cerr << "hsvsim: --vcd-frames " << o.vcd_frames.first << ".." << o.vcd_frames.last
                << (o.vcd.empty()  ? ": needs --vcd"
                    : waves.window ? ": excludes --vcd-window"
                                   : ": not frames of the run (" + description + ")")
                << "\n";
      return kExitUsage;
    }
    waves.frames = std::make_pair(*first, *last);
  }
  // The frame whose images are written: --images-frame, else the middle one of the run.
  std::size_t images_at = frames.size() / 2;
  if (o.has_images_frame) {
    const auto it = std::find_if(frames.begin(), frames.end(),
                                 [&](const golden::Frame& f) { return f.index == o.images_frame; });
    if (it == frames.end()) {
      std::cerr << "hsvsim: --images-frame " << o.images_frame << ": not a frame of the run ("
                << description << ")\n";
      return kExitUsage;
    }
    images_at = static_cast<std::size_t>(it - frames.begin());
  }
  if (!o.vcd.empty()) {
    // The trace goes to a scratch file first: make sure it can, before any output.
    try {
      const auto dir = std::filesystem::path(o.vcd).parent_path();
      if (!dir.empty()) makeDirectories(dir.string());
    } catch (const std::exception& e) {
      std::cerr << "hsvsim: " << e.what() << "\n";
      return kExitOutput;
    }
    const std::string probe = traceScratchPath(o.vcd) + ".vcd";
    if (!std::ofstream(probe)) {
      std::cerr << "hsvsim: " << o.vcd << ": cannot be written\n";
      return kExitOutput;
    }
    std::remove(probe.c_str());
  }
  // From here on the output directory says whether the run finished (run_status.h).
  std::optional<RunStatus> status;
  if (!o.check_only) {
    try {
      makeDirectories(o.out_dir);
      status.emplace(o.out_dir, "run");
      // The whole resolved configuration: `run --config <out>/config.json` repeats the run.
      writeFileAtomically(o.out_dir + "/config.json",
                          hw::dumpPipelineConfig(config).dump(2) + "\n");
    } catch (const std::exception& e) {
      std::cerr << "hsvsim: " << e.what() << "\n";
      return kExitOutput;
    }
  }
  auto fail = [&](int exit_code, const std::string& error) {
    if (status) return status->fail(exit_code, error);
    std::cerr << "hsvsim: " << error << "\n";
    return exit_code;
  };

  Progress progress(frames.size(), o.algorithms.size(), !o.quiet && !o.check_only);

  // The scoreboard, in simulation: golden per frame and algorithm. The chosen frame's
  // results are kept for its images, written after the simulation: no file is written (nor
  // any exception thrown) on a SystemC thread's stack.
  std::vector<AlgorithmVerdict> verdicts(o.algorithms.size());
  std::vector<golden::FrameResult> image_results;
  // The 1-bit Smin / Smax encoding and the shared sample point keep the shadow mask exact but
  // not the resolved stencil or the counters (docs/hardware.md).
  const bool compare_stencil = config.smin_smax_bits == 8 && !config.shared_sample;
  auto index_of = [&](golden::Algorithm a) {
    return static_cast<std::size_t>(std::find(o.algorithms.begin(), o.algorithms.end(), a) -
                                    o.algorithms.begin());
  };
  const TlmFrameSink sink = [&](std::size_t i, golden::Algorithm alg, const hw::FrameWork& work) {
    const golden::FrameContext ctx(frames[i]);
    const golden::FrameResult expected = golden::renderShadows(ctx, {alg, config.tile_size});
    AlgorithmVerdict& v = verdicts[index_of(alg)];
    ++v.frames_checked;
    const FrameCheck check = checkFrame(ctx, expected, work.result, compare_stencil);
    if (!check.exact) {
      if (v.frames_differing++ == 0) v.first_difference = check.message;
    }
    // After a delay-stream overflow the model does more per-pixel work than golden's ideal.
    if (compare_stencil && work.volumes_overflowed == 0 && v.first_counter_difference.empty()) {
      v.first_counter_difference =
          counterDifference(frames[i], expected.counters, work.result.counters);
    }
    progress.frameDone();
    if (!o.check_only && o.images && i == images_at) image_results.push_back(work.result);
  };

  TlmRun run;
  try {
    run = runTlmModel(frames, o.algorithms, config, sink, waves);
  } catch (const mem::ConfigError& e) {
    return fail(kExitUsage, e.what());
  } catch (const std::invalid_argument& e) {
    return fail(kExitUsage, description + ": " + e.what());
  } catch (const sc_core::sc_report& e) {
    return fail(kExitModel, std::string("the model stopped: ") + e.what());
  } catch (const std::runtime_error& e) {
    return fail(kExitOutput, e.what());
  }
  progress.finish();
  if (!run.completed) return fail(kExitModel, "the model stopped: " + run.failure);
  if (!image_results.empty()) {
    try {
      writeFrameImages(o.out_dir, frames[images_at], golden::FrameContext(frames[images_at]).depth,
                       image_results);
    } catch (const std::runtime_error& e) {
      return fail(kExitOutput, e.what());
    }
  }

  TlmReportInput report{description, frames[0].width, frames[0].height, &config,
                        &run,        verdicts,        compare_stencil};
  bool exact = true;
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const AlgorithmVerdict& v = verdicts[i];
    const std::string label(golden::algorithmLabel(run.algorithms[i].algorithm));
    if (!v.exact()) {
      exact = false;
      std::cerr << "hsvsim: " << label << " differs from golden: " << v.first_difference << "\n";
    }
    if (!v.first_counter_difference.empty()) {
      std::cerr << "hsvsim: " << label
                << " counters differ from golden: " << v.first_counter_difference << "\n";
    }
  }
  if (o.check_only) {
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      std::cout << golden::algorithmLabel(run.algorithms[i].algorithm) << ": "
                << verdictText(verdicts[i], compare_stencil) << " (" << verdicts[i].frames_checked
                << " frames)\n";
    }
    return exact ? kExitOk : kExitMismatch;
  }
  const std::string text = formatTlmReport(report);
  try {
    writeFileAtomically(o.out_dir + "/report.txt", text);
    writeFileAtomically(o.out_dir + "/report.csv", formatTlmCsv(report));
    writeFileAtomically(o.out_dir + "/stats.json", formatTlmStatsJson(report));
  } catch (const std::runtime_error& e) {
    return fail(kExitOutput, e.what());
  }
  std::cout << text;
  return status->complete(exact ? kExitOk : kExitMismatch);
}

}  // namespace hsvsim::testbench
