#include "report/tlm_session.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "config/build_info.h"
#include "config/config_error.h"
#include "config/pipeline_config.h"
#include "config/run_configuration.h"
#include "golden/depth_bounds_precondition.h"
#include "golden/frame_context.h"
#include "golden/tile_grid.h"
#include "modules/fault_catalog.h"
#include "modules/rtl_mutations.h"
#include "report/coverage_report.h"
#include "report/exit_code.h"
#include "report/frame_images.h"
#include "report/output_directory.h"
#include "report/rtl_code_coverage.h"
#include "report/run_status.h"
#include "report/tlm_report.h"
#include "stimuli/output_file.h"
#include "stimuli/stream_error.h"
#include "testbench/frame_source.h"
#include "testbench/run_scoreboard.h"
#include "testbench/tlm_run.h"
#include "testbench/wave_trace.h"
#include "tlm/coverage.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::report {
namespace {

using testbench::FrameSource;
using testbench::InputOptions;
using testbench::TlmRun;
using testbench::WaveOptions;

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

// A step of the command that failed, with the exit code it means.
struct CommandFailure {
  int exit_code;
  std::string message;
};

WaveOptions waveOptions(const TlmSessionOptions& o) {
  WaveOptions waves;
  waves.vcd = o.vcd;
  try {
    if (!o.vcd_sample.empty()) {
      if (o.vcd.empty()) throw std::invalid_argument("--vcd-sample needs --vcd");
      waves.sample = testbench::parseTime(o.vcd_sample, "--vcd-sample");
      if (waves.sample < sc_core::sc_time(1, sc_core::SC_NS)) {
        throw std::invalid_argument("--vcd-sample " + o.vcd_sample + ": must be at least 1ns");
      }
    }
    if (!o.vcd_window.empty()) {
      if (o.vcd.empty()) throw std::invalid_argument("--vcd-window needs --vcd");
      waves.window = testbench::parseTimeWindow(o.vcd_window);
    }
  } catch (const std::invalid_argument& e) {
    throw CommandFailure{kExitUsage, e.what()};
  }
  return waves;
}

// Every frame of the input, read before any output is made.
std::vector<golden::Frame> readFrames(const InputOptions& input, std::string& description) {
  std::vector<golden::Frame> frames;
  try {
    FrameSource source(input);
    description = source.description();
    golden::Frame f;
    while (source.next(f)) frames.push_back(std::move(f));
  } catch (const config::InputError& e) {
    throw CommandFailure{kExitUsage, e.what()};
  }
  if (frames.empty()) {
    throw CommandFailure{kExitUsage, description + ": the stream holds no frame"};
  }
  return frames;
}

// The position in the run of the frame the input numbers `index`.
std::optional<std::size_t> positionOf(const std::vector<golden::Frame>& frames,
                                      std::uint32_t index) {
  const auto it = std::find_if(frames.begin(), frames.end(),
                               [&](const golden::Frame& f) { return f.index == index; });
  if (it == frames.end()) return std::nullopt;
  return static_cast<std::size_t>(it - frames.begin());
}

// --vcd-frames as positions in the run.
std::pair<std::size_t, std::size_t> vcdFramePositions(const TlmSessionOptions& o,
                                                      const WaveOptions& waves,
                                                      const std::vector<golden::Frame>& frames,
                                                      const std::string& description) {
  const auto first = positionOf(frames, o.vcd_frames.first);
  const auto last = positionOf(frames, o.vcd_frames.last);
  if (o.vcd.empty() || waves.window || !first || !last || *last < *first) {
    throw CommandFailure{kExitUsage,
                         "--vcd-frames " + std::to_string(o.vcd_frames.first) + ".." +
                             std::to_string(o.vcd_frames.last) +
                             (o.vcd.empty()  ? ": needs --vcd"
                              : waves.window ? ": excludes --vcd-window"
                                             : ": not frames of the run (" + description + ")")};
  }
  return {*first, *last};
}

// The position of the frame whose images are written: --images-frame, else the middle one.
std::size_t imagesFramePosition(const TlmSessionOptions& o,
                                const std::vector<golden::Frame>& frames,
                                const std::string& description) {
  if (!o.has_images_frame) return frames.size() / 2;
  const auto at = positionOf(frames, o.images_frame);
  if (!at) {
    throw CommandFailure{kExitUsage, "--images-frame " + std::to_string(o.images_frame) +
                                         ": not a frame of the run (" + description + ")"};
  }
  return *at;
}

// An unsigned decimal or 0x hexadecimal number, nothing else.
std::optional<std::uint64_t> readAddress(const std::string& text) {
  const bool hex = text.rfind("0x", 0) == 0 || text.rfind("0X", 0) == 0;
  const std::string digits = hex ? text.substr(2) : text;
  const char* allowed = hex ? "0123456789abcdefABCDEF" : "0123456789";
  if (digits.empty() || digits.size() > (hex ? 16u : 19u) ||
      digits.find_first_not_of(allowed) != std::string::npos) {
    return std::nullopt;
  }
  return std::stoull(digits, nullptr, hex ? 16 : 10);
}

// --trace-tile and --trace-address armed in `trace`; the CSV's path, empty without either.
std::string armTrace(const TlmSessionOptions& o, const config::PipelineConfig& config,
                     const golden::Frame& frame, mem::TransactionTrace& trace) {
  if (o.trace_tile.empty() && o.trace_address.empty()) {
    if (!o.trace_csv.empty()) {
      throw CommandFailure{kExitUsage, "--trace-csv needs --trace-tile or --trace-address"};
    }
    return {};
  }
  if (!o.trace_tile.empty()) {
    const golden::TileGrid grid(frame.width, frame.height, config.frame.tile_size);
    const auto comma = o.trace_tile.find(',');
    const auto x = readAddress(o.trace_tile.substr(0, comma));
    const auto y =
        comma == std::string::npos ? std::nullopt : readAddress(o.trace_tile.substr(comma + 1));
    if (!x || !y || *x >= static_cast<std::uint64_t>(grid.tilesX()) ||
        *y >= static_cast<std::uint64_t>(grid.tilesY())) {
      throw CommandFailure{kExitUsage, "--trace-tile " + o.trace_tile +
                                           ": expected X,Y of a tile in 0.." +
                                           std::to_string(grid.tilesX() - 1) + ", 0.." +
                                           std::to_string(grid.tilesY() - 1)};
    }
    trace.armTile(grid.tileIndex(static_cast<std::int32_t>(*x), static_cast<std::int32_t>(*y)));
  }
  if (!o.trace_address.empty()) {
    const auto dots = o.trace_address.find("..");
    const auto first = readAddress(o.trace_address.substr(0, dots));
    const auto last =
        dots == std::string::npos ? first : readAddress(o.trace_address.substr(dots + 2));
    if (!first || !last || *last < *first || *last == UINT64_MAX) {
      throw CommandFailure{kExitUsage, "--trace-address " + o.trace_address +
                                           ": expected A..B or A (decimal or 0x hex, A <= B)"};
    }
    trace.addRange({*first, *last + 1});
  }
  if (!o.trace_csv.empty()) return o.trace_csv;
  if (o.check_only) {
    throw CommandFailure{kExitUsage,
                         "--trace-tile and --trace-address need --trace-csv FILE with check"};
  }
  return o.out_dir + "/trace.csv";
}

// The trace goes to a scratch file beside it first: make sure it can, before any output.
void checkVcdWritable(const std::string& vcd) {
  try {
    const auto dir = std::filesystem::path(vcd).parent_path();
    if (!dir.empty()) stimuli::makeDirectories(dir.string());
  } catch (const std::exception& e) {
    throw CommandFailure{kExitOutput, e.what()};
  }
  const std::string probe = testbench::traceScratchPath(vcd) + ".vcd";
  if (!std::ofstream(probe)) throw CommandFailure{kExitOutput, vcd + ": cannot be written"};
  std::remove(probe.c_str());
}

TlmRun simulate(const std::vector<golden::Frame>& frames, const TlmSessionOptions& o,
                const config::PipelineConfig& config, const modules::DebugHooks& hooks,
                const WaveOptions& waves, testbench::RunScoreboard& scoreboard,
                const std::string& description) {
  TlmRun run;
  try {
    run = testbench::runTlmModel(
        frames, o.algorithms, config,
        [&](std::size_t i, golden::Algorithm alg, const modules::FrameWork& work) {
          scoreboard.check(i, alg, work);
        },
        waves, hooks);
  } catch (const config::ConfigError& e) {
    throw CommandFailure{kExitUsage, e.what()};
  } catch (const std::invalid_argument& e) {
    throw CommandFailure{kExitUsage, description + ": " + e.what()};
  } catch (const sc_core::sc_report& e) {
    throw CommandFailure{kExitModel, std::string("the model stopped: ") + e.what()};
  } catch (const std::runtime_error& e) {
    throw CommandFailure{kExitOutput, e.what()};
  }
  scoreboard.finish();
  if (!run.completed) throw CommandFailure{kExitModel, "the model stopped: " + run.failure};
  return run;
}

// Says on stderr which algorithms differ from golden; true when none does.
bool reportDifferences(const TlmRun& run, const std::vector<AlgorithmVerdict>& verdicts) {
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
  return exact;
}

void writeRunOutputs(const std::string& out_dir, const TlmReportInput& report,
                     const std::string& text) {
  try {
    stimuli::writeFileAtomically(out_dir + "/report.txt", text);
    stimuli::writeFileAtomically(out_dir + "/report.csv", formatTlmCsv(report));
    stimuli::writeFileAtomically(out_dir + "/stats.json", formatTlmStatsJson(report));
    // The one value that differs between two runs of the same inputs: apart, so that
    // stats.json is the same file every time (`hsvsim diff`).
    stimuli::writeFileAtomically(
        out_dir + "/wall_time.json",
        "{\"wall_seconds\": " + std::to_string(report.run->wall_seconds) + "}\n");
  } catch (const std::runtime_error& e) {
    throw CommandFailure{kExitOutput, e.what()};
  }
}

// What the session has read and checked before the simulation starts.
struct PreparedRun {
  config::PipelineConfig config;
  mem::ArmedFault fault = nullptr;
  WaveOptions waves;
  std::vector<golden::Frame> frames;
  std::string description;  // of the input
  std::size_t images_at = 0;
  std::string trace_csv;  // empty: no trace
  mem::TransactionTrace trace;
  std::optional<BottleneckStudy> bottleneck;
};

// Verilator's code coverage of the run's RTL blocks into --rtl-coverage's file; its summary
// line, empty without the option.
std::string writeRtlCoverage(const TlmSessionOptions& o, const TlmRun& run) {
  if (o.rtl_coverage.empty()) return {};
  try {
    const CodeCoverage points = parseCodeCoverage(run.rtl_coverage, "Verilator's coverage data");
    stimuli::writeFileAtomically(o.rtl_coverage, formatCodeCoverage(points));
    return codeCoverageSummaryLine(summarizeCodeCoverage(points)) + " (" + o.rtl_coverage + ")\n";
  } catch (const std::runtime_error& e) {
    throw CommandFailure{kExitOutput, e.what()};
  }
}

// --rtl-coverage measures RTL blocks as designed: it needs one to run, and no mutation.
void checkRtlCoverage(const TlmSessionOptions& o, const PreparedRun& p) {
  if (o.rtl_coverage.empty()) return;
  if (!p.config.rtl.any()) {
    throw CommandFailure{kExitUsage,
                         "--rtl-coverage " + o.rtl_coverage +
                             ": no RTL block runs (set rtl.all=true, or an rtl.* block)"};
  }
  if (modules::armedMutation(p.fault)) {
    throw CommandFailure{kExitUsage, "--rtl-coverage " + o.rtl_coverage + ": --inject " + o.inject +
                                         " runs a mutated block, which has no coverage build"};
  }
}

// Whether a rerun of the bottleneck study was not bit-exact against golden.
bool rerunMismatched(const std::optional<BottleneckStudy>& study) {
  return study && std::any_of(study->runs.begin(), study->runs.end(),
                              [](const PerturbedRun& r) { return r.mismatch; });
}

// The bottleneck study's reruns, from the configuration the run has written.
BottleneckStudy studyBottleneck(const TlmSessionOptions& o, const config::PipelineConfig& config) {
  BottleneckStudy study;
  try {
    study = o.bottleneck(config, o.out_dir);
  } catch (const config::InputError& e) {
    throw CommandFailure{kExitUsage, e.what()};
  } catch (const std::runtime_error& e) {
    throw CommandFailure{kExitOutput, e.what()};
  }
  if (study.stopped_by_signal != 0) {
    throw CommandFailure{
        128 + study.stopped_by_signal,
        "the bottleneck study stopped by signal " + std::to_string(study.stopped_by_signal)};
  }
  for (const PerturbedRun& r : study.runs) {
    if (r.mismatch)
      std::cerr << "hsvsim: bottleneck " << r.resource << ": " << r.not_measured << "\n";
  }
  return study;
}

// The run once its inputs are read; `status` is set for `run`, empty for `check`.
int runChecked(const TlmSessionOptions& o, PreparedRun& prepared,
               std::optional<RunStatus>& status) {
  auto& [config, fault, waves, frames, description, images_at, trace_csv, trace, bottleneck] =
      prepared;
  const modules::DebugHooks hooks{fault, trace_csv.empty() ? nullptr : &trace,
                                  !o.rtl_coverage.empty()};
  const bool keep_images = !o.check_only && o.images;
  testbench::RunScoreboard scoreboard(frames, o.algorithms, config,
                                      keep_images ? std::optional(images_at) : std::nullopt,
                                      !o.quiet && !o.check_only);
  const TlmRun run = simulate(frames, o, config, hooks, waves, scoreboard, description);
  if (!trace_csv.empty()) {
    try {
      stimuli::OutputFile out(trace_csv);
      trace.writeCsv([&](std::string_view bytes) { out.write(bytes.data(), bytes.size()); });
      out.commit();
    } catch (const std::runtime_error& e) {
      throw CommandFailure{kExitOutput, e.what()};
    }
  }
  if (!scoreboard.imageResults().empty()) {
    try {
      writeFrameImages(o.out_dir, frames[images_at], golden::FrameContext(frames[images_at]).depth,
                       scoreboard.imageResults());
    } catch (const std::runtime_error& e) {
      throw CommandFailure{kExitOutput, e.what()};
    }
  }
  const bool exact = reportDifferences(run, scoreboard.verdicts());
  const bool compare_stencil = scoreboard.compareStencil();
  const CoverageData coverage = mem::coverage().snapshot();
  if (!o.coverage.empty()) {
    try {
      stimuli::writeFileAtomically(o.coverage, coverageJson(coverage).dump(1) + "\n");
    } catch (const std::runtime_error& e) {
      throw CommandFailure{kExitOutput, e.what()};
    }
  }
  const std::string rtl_coverage_line = writeRtlCoverage(o, run);
  if (o.check_only) {
    for (std::size_t i = 0; i < scoreboard.verdicts().size(); ++i) {
      const AlgorithmVerdict& v = scoreboard.verdicts()[i];
      std::cout << golden::algorithmLabel(run.algorithms[i].algorithm) << ": "
                << verdictText(v, compare_stencil) << " (" << v.frames_checked << " frames)\n";
    }
    return exact ? kExitOk : kExitMismatch;
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(frames.size());
  for (const golden::Frame& f : frames) indices.push_back(f.index);
  const TlmReportInput report{description,
                              frames[0].width,
                              frames[0].height,
                              indices,
                              &config,
                              &run,
                              scoreboard.verdicts(),
                              compare_stencil,
                              bottleneck ? &bottleneck->runs : nullptr};
  const std::string text = formatTlmReport(report);
  writeRunOutputs(o.out_dir, report, text);
  std::cout << text << "\n"
            << coverageSummaryLine(coverage)
            << (o.coverage.empty() ? "; --coverage FILE writes every bin\n" : "\n")
            << rtl_coverage_line;
  return status->complete(exact && !rerunMismatched(bottleneck) ? kExitOk : kExitMismatch);
}

}  // namespace

int runTlmSession(const TlmSessionOptions& o) {
  std::optional<RunStatus> status;
  try {
    PreparedRun p;
    try {
      p.config = o.config_document.is_null()
                     ? config::loadConfiguration(o.config_file, o.settings)
                     : config::loadConfiguration(o.config_document, o.settings);
    } catch (const config::ConfigError& e) {
      throw CommandFailure{kExitUsage, e.what()};
    }
    if (!o.inject.empty()) {
      p.fault = modules::faultNamed(o.inject);
      if (!p.fault) {
        throw CommandFailure{kExitUsage,
                             "--inject " + o.inject + ": expected one of " + modules::faultNames()};
      }
      std::cerr << "hsvsim: warning: fault " << o.inject
                << " armed (--inject): the model is deliberately wrong\n";
    }
    checkRtlCoverage(o, p);
    p.waves = waveOptions(o);
    p.frames = readFrames(o.input, p.description);
    // Scenes keep DB's precondition by construction (scene_test); streams may not.
    if (!o.input.stream.empty()) warnOfDepthBoundsViolations(p.frames, o.algorithms);
    if (o.has_vcd_frames) {
      p.waves.frames = vcdFramePositions(o, p.waves, p.frames, p.description);
    }
    p.images_at = imagesFramePosition(o, p.frames, p.description);
    p.trace_csv = armTrace(o, p.config, p.frames[0], p.trace);
    if (!o.vcd.empty()) checkVcdWritable(o.vcd);
    // From here on the output directory says whether the run finished (run_status.h).
    if (!o.check_only) {
      try {
        takeOutputDirectory(o.out_dir, "run", o.force);
      } catch (const config::InputError& e) {
        throw CommandFailure{kExitUsage, e.what()};
      } catch (const std::runtime_error& e) {
        throw CommandFailure{kExitOutput, e.what()};
      }
      try {
        stimuli::makeDirectories(o.out_dir);
        status.emplace(o.out_dir, "run");
        // The whole resolved configuration: `run --config <out>/config.json` repeats the run.
        // The stamp says which hsvsim ran it; the configuration reader passes over it.
        nlohmann::json resolved = config::dumpPipelineConfig(p.config);
        resolved[config::kBuildStampKey] = config::buildStamp<nlohmann::json>();
        stimuli::writeFileAtomically(o.out_dir + "/config.json", resolved.dump(2) + "\n");
      } catch (const std::exception& e) {
        throw CommandFailure{kExitOutput, e.what()};
      }
      if (o.bottleneck) p.bottleneck = studyBottleneck(o, p.config);
    }
    return runChecked(o, p, status);
  } catch (const CommandFailure& f) {
    if (status) return status->fail(f.exit_code, f.message);
    std::cerr << "hsvsim: " << f.message << "\n";
    return f.exit_code;
  }
}

}  // namespace hsvsim::report
