#include "testbench/tlm_run.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include <tlm>

#include "modules/pipeline.h"
#include "modules/unit_activity.h"
#include "modules/watchdog.h"
#include "rtl/code_coverage_data.h"
#include "testbench/done_notifier.h"
#include "testbench/stimulus_driver.h"

namespace hsvsim::testbench {
namespace {

void checkFrameSizes(const std::vector<golden::Frame>& frames) {
  if (frames.empty()) throw std::invalid_argument("no frame to run");
  for (const golden::Frame& f : frames) {
    if (f.width != frames[0].width || f.height != frames[0].height) {
      throw std::invalid_argument(
          "frame " + std::to_string(f.index) + " is " + std::to_string(f.width) + "x" +
          std::to_string(f.height) + ", frame " + std::to_string(frames[0].index) + " " +
          std::to_string(frames[0].width) + "x" + std::to_string(frames[0].height) +
          ": a run needs frames of one size");
    }
  }
}

// Records each finished frame of one pipeline in the run: its times, its DRAM traffic and
// every module's statistics, each module's frame then closed; hands the frame to the sink.
class FrameRecorder {
 public:
  FrameRecorder(TlmAlgorithmRun& record, modules::Pipeline& pipeline, const TlmFrameSink& sink)
      : record_(record), pipeline_(pipeline), sink_(sink) {}

  void operator()(std::size_t frame, const modules::FrameWork& work) {
    if (sources_.empty()) sources_ = mem::statisticsSources(pipeline_);
    TlmFrame f;
    f.counters = work.result.counters;
    f.times = work.times;
    f.volumes_overflowed = work.volumes_overflowed;
    const mem::Dram& dram = pipeline_.memory().dram();
    f.dram_read = dram.bytesRead();
    f.dram_written = dram.bytesWritten();
    f.statistics = mem::readStatistics(pipeline_, sources_);
    for (mem::StatisticsSource* s : sources_) s->closeFrame();
    record_.frames.push_back(std::move(f));
    if (sink_) sink_(frame, record_.algorithm, work);
  }

 private:
  TlmAlgorithmRun& record_;
  modules::Pipeline& pipeline_;
  const TlmFrameSink& sink_;
  std::vector<mem::StatisticsSource*> sources_;  // found at the first frame's end
};

// Why a run that did not complete stopped.
std::string failureReport(const modules::Watchdog& watchdog) {
  const std::string blocked = modules::blockedUnitsReport();
  return watchdog.fired() ? "the watchdog stopped the run: " + blocked
                          : "deadlock: no event pending with work left: " +
                                (blocked.empty() ? std::string("no unit blocked") : blocked);
}

// The simulated time of frames [first, last] of the run: from the first pipeline's start
// of the first to the last pipeline's end of the last.
TimeWindow framesWindow(const TlmRun& run, std::size_t first, std::size_t last) {
  TimeWindow window{run.algorithms[0].frames[first].times.begin,
                    run.algorithms[0].frames[last].times.lighting_end};
  for (const TlmAlgorithmRun& a : run.algorithms) {
    window.begin = std::min(window.begin, a.frames[first].times.begin);
    window.end = std::max(window.end, a.frames[last].times.lighting_end);
  }
  return window;
}

}  // namespace

TlmRun runTlmModel(const std::vector<golden::Frame>& frames,
                   const std::vector<golden::Algorithm>& algorithms,
                   const config::PipelineConfig& config, const TlmFrameSink& sink,
                   const WaveOptions& waves, const modules::DebugHooks& hooks) {
  checkFrameSizes(frames);
  tlm::tlm_global_quantum::instance().set(
      sc_core::sc_time(config.pipeline.quantum_ns, sc_core::SC_NS));

  TlmRun run;
  run.algorithms.resize(algorithms.size());
  std::vector<std::unique_ptr<modules::Pipeline>> pipelines;
  std::vector<std::unique_ptr<StimulusDriver>> drivers;
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    run.algorithms[a].algorithm = algorithms[a];
    const std::string key(golden::algorithmKey(algorithms[a]));
    pipelines.push_back(std::make_unique<modules::Pipeline>(
        key.c_str(), algorithms[a], config, frames[0].width, frames[0].height, hooks));
    for (const modules::Unit* u : pipelines.back()->units()) {
      run.algorithms[a].units.emplace_back(u->basename());
    }
    drivers.push_back(std::make_unique<StimulusDriver>(
        (key + "_driver").c_str(), *pipelines.back(), frames,
        FrameRecorder(run.algorithms[a], *pipelines.back(), sink)));
  }
  auto finished = [&] {
    return std::all_of(drivers.begin(), drivers.end(), [](const auto& d) { return d->finished(); });
  };
  sc_core::sc_event all_done("all_done");
  modules::Watchdog watchdog("watchdog",
                             sc_core::sc_time(config.pipeline.watchdog_us, sc_core::SC_US),
                             finished, all_done);
  DoneNotifier notifier("done_notifier", drivers, all_done);
  std::unique_ptr<WaveTrace> trace;
  if (!waves.vcd.empty()) {
    std::vector<modules::Pipeline*> traced;
    traced.reserve(pipelines.size());
    for (const auto& p : pipelines) traced.push_back(p.get());
    trace = std::make_unique<WaveTrace>("waves", waves.vcd, traced, waves.window, waves.sample,
                                        finished, all_done);
  }

  const auto start = std::chrono::steady_clock::now();
  sc_core::sc_start();
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.completed = finished();
  if (!run.completed) run.failure = failureReport(watchdog);
  if (hooks.rtl_coverage) run.rtl_coverage = rtl::codeCoverageData();
  if (trace && run.completed) {
    std::optional<TimeWindow> window;
    if (waves.frames) window = framesWindow(run, waves.frames->first, waves.frames->second);
    trace->finish(window);
  }
  return run;
}

double runStatistic(const TlmAlgorithmRun& run, const std::string& module,
                    const std::string& name) {
  std::vector<double> per_frame;
  mem::StatisticKind kind = mem::StatisticKind::Sum;
  for (const TlmFrame& f : run.frames) {
    for (const mem::SourceStatistics& m : f.statistics) {
      if (m.module != module) continue;
      for (const mem::Statistic& s : m.entries) {
        if (s.name != name) continue;
        per_frame.push_back(s.value);
        kind = s.kind;
      }
    }
  }
  return mem::combineFrames(kind, per_frame);
}

}  // namespace hsvsim::testbench
