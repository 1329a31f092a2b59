#include "sweep/bottleneck_study.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "report/exit_code.h"
#include "stimuli/output_file.h"
#include "stimuli/submission_order.h"
#include "sweep/child_process.h"
#include "sweep/perturbations.h"
#include "sweep/sweep_state.h"

namespace hsvsim::sweep {
namespace {

namespace fs = std::filesystem;

// The options that give a rerun the run's frames.
std::vector<std::string> inputArguments(const testbench::InputOptions& in) {
  if (!in.stream.empty()) return {"--stream", in.stream};
  std::vector<std::string> args;
  if (!in.scene.empty()) args.insert(args.end(), {"--scene", in.scene});
  if (in.has_frames) {
    args.insert(args.end(), {"--frames", std::to_string(in.frames.first) + ".." +
                                             std::to_string(in.frames.last)});
  }
  if (in.width != 0) {
    args.insert(args.end(),
                {"--resolution", std::to_string(in.width) + "x" + std::to_string(in.height)});
  }
  if (in.volume_order) {
    args.insert(args.end(), {"--volume-order", stimuli::volumeOrderName(*in.volume_order)});
  }
  if (in.triangle_order) {
    args.insert(args.end(), {"--triangle-order", stimuli::triangleOrderName(*in.triangle_order)});
  }
  return args;
}

// Each algorithm's frame times from a rerun's stats.json.
std::map<std::string, std::vector<double>> frameTimes(const fs::path& stats) {
  const nlohmann::ordered_json j = readStatsFile(stats);
  std::map<std::string, std::vector<double>> out;
  for (const auto& [key, algorithm] : j["algorithms"].items()) {
    out[key] = frameTimesNs(algorithm["statistics"]);
  }
  return out;
}

// What a rerun that did not end well leaves for the report.
void recordFailure(report::PerturbedRun& r, const ChildExit& exit, const fs::path& dir) {
  const std::string why = runDirectoryError(dir);
  const std::string log = " (" + (dir / "log.txt").string() + ")";
  if (exit.signal != 0) {
    r.not_measured = "its rerun was ended by signal " + std::to_string(exit.signal) + log;
  } else if (exit.exit_code == report::kExitMismatch) {
    r.mismatch = true;
    r.not_measured = "its rerun is not bit-exact against golden: " + why + log;
  } else {
    r.not_measured = "its rerun failed (exit " + std::to_string(exit.exit_code) + "): " + why + log;
  }
}

}  // namespace

report::BottleneckStudy runBottleneckStudy(const BottleneckStudyOptions& o,
                                           const config::PipelineConfig& config,
                                           const std::string& out_dir) {
  const std::vector<Perturbation> perturbations = perturbationsOf(config);
  report::BottleneckStudy study;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < perturbations.size(); ++i) {
    const Perturbation& p = perturbations[i];
    report::PerturbedRun r{p.resource, p.what, p.settingsText(), {}, {}, false};
    if (!p.not_applicable.empty()) {
      r.not_measured = "not applicable: " + p.not_applicable;
    } else {
      todo.push_back(i);
    }
    study.runs.push_back(std::move(r));
  }
  const fs::path root = fs::path(out_dir) / "bottleneck";
  std::vector<std::string> common{executablePath(), "run", "--config",
                                  (fs::path(out_dir) / "config.json").string()};
  for (std::string& a : inputArguments(o.input)) common.push_back(std::move(a));
  common.insert(common.end(),
                {"--algorithm", golden::algorithmKeyList(o.algorithms), "--no-images", "--quiet"});
  const unsigned jobs = std::max(1u, o.jobs);
  if (!o.quiet) {
    std::cerr << "hsvsim: bottleneck: " << todo.size()
              << " reruns, each with one resource twice as good, " << jobs << " at a time\n";
  }
  TerminationSignals signals;
  JobPool pool(signals, jobs);
  const auto start = [&](std::size_t k) {
    const Perturbation& p = perturbations[todo[k]];
    const fs::path dir = root / p.resource;
    stimuli::makeDirectories(dir.string());
    std::vector<std::string> args = common;
    args.insert(args.end(), {"--out", dir.string()});
    for (const auto& [key, value] : p.settings) {
      args.insert(args.end(), {"--set", key + "=" + value.dump()});
    }
    return startChild(args, (dir / "log.txt").string());
  };
  const auto ended = [&](std::size_t k, const ChildExit& exit) {
    report::PerturbedRun& r = study.runs[todo[k]];
    const fs::path dir = root / r.resource;
    if (exit.signal != 0 || exit.exit_code != report::kExitOk) {
      recordFailure(r, exit, dir);
      return;
    }
    try {
      r.frame_ns = frameTimes(dir / "stats.json");
    } catch (const config::InputError& e) {
      r.not_measured = std::string("its rerun's results: ") + e.what();
    }
  };
  study.stopped_by_signal = pool.run(todo.size(), start, ended, [] { return true; });
  return study;
}

report::BottleneckStudyRunner bottleneckStudyRunner(BottleneckStudyOptions options) {
  return [options = std::move(options)](const config::PipelineConfig& config,
                                        const std::string& out_dir) {
    return runBottleneckStudy(options, config, out_dir);
  };
}

}  // namespace hsvsim::sweep
