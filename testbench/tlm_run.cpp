#include "testbench/tlm_run.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include <tlm>

#include "modules/pipeline.h"
#include "modules/unit_activity.h"
#include "modules/watchdog.h"
#include "testbench/stimulus_driver.h"

namespace hsvsim::testbench {
namespace {

TrafficBytes dramBytes(const mem::Dram& dram, bool written) {
  TrafficBytes b{};
  for (std::size_t c = 0; c < mem::kTrafficClassCount; ++c) {
    const auto cls = static_cast<mem::TrafficClass>(c);
    b[c] = written ? dram.bytesWritten(cls) : dram.bytesRead(cls);
  }
  return b;
}

TrafficBytes minus(const TrafficBytes& a, const TrafficBytes& b) {
  TrafficBytes d{};
  for (std::size_t c = 0; c < d.size(); ++c) d[c] = a[c] - b[c];
  return d;
}

}  // namespace

TlmRun runTlmModel(const std::vector<golden::Frame>& frames,
                   const std::vector<golden::Algorithm>& algorithms,
                   const hw::PipelineConfig& config, const TlmFrameSink& sink,
                   const WaveOptions& waves) {
  TlmRun run;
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
  tlm::tlm_global_quantum::instance().set(sc_core::sc_time(config.quantum_ns, sc_core::SC_NS));

  std::vector<std::unique_ptr<hw::Pipeline>> pipelines;
  std::vector<std::unique_ptr<StimulusDriver>> drivers;
  std::vector<TrafficBytes> last_read(algorithms.size()), last_written(algorithms.size());
  run.algorithms.resize(algorithms.size());
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    const golden::Algorithm alg = algorithms[a];
    run.algorithms[a].algorithm = alg;
    const std::string key(golden::algorithmKey(alg));
    pipelines.push_back(std::make_unique<hw::Pipeline>(key.c_str(), alg, config, frames[0].width,
                                                       frames[0].height));
    hw::Pipeline* p = pipelines.back().get();
    auto on_frame = [&run, &sink, &last_read, &last_written, p, a, alg](std::size_t frame,
                                                                        const hw::FrameWork& work) {
      TlmFrame f;
      f.counters = work.result.counters;
      f.times = work.times;
      f.volumes_overflowed = work.volumes_overflowed;
      const TrafficBytes r = dramBytes(p->memory().dram(), false);
      const TrafficBytes w = dramBytes(p->memory().dram(), true);
      f.dram_read = minus(r, last_read[a]);
      f.dram_written = minus(w, last_written[a]);
      last_read[a] = r;
      last_written[a] = w;
      run.algorithms[a].frames.push_back(f);
      if (sink) sink(frame, alg, work);
    };
    drivers.push_back(
        std::make_unique<StimulusDriver>((key + "_driver").c_str(), *p, frames, on_frame));
  }
  sc_core::sc_event all_done("all_done");
  auto finished = [&] {
    for (const auto& d : drivers) {
      if (!d->finished()) return false;
    }
    return true;
  };
  hw::Watchdog watchdog("watchdog", sc_core::sc_time(config.watchdog_us, sc_core::SC_US), finished,
                        all_done);
  struct DoneNotifier : sc_core::sc_module {
    DoneNotifier(const sc_core::sc_module_name& n, std::vector<std::unique_ptr<StimulusDriver>>& d,
                 sc_core::sc_event& done)
        : sc_core::sc_module(n), drivers(d), all_done(done) {
      SC_HAS_PROCESS(DoneNotifier);
      SC_THREAD(run);
    }
    void run() {
      for (const auto& d : drivers) {
        if (!d->finished()) wait(d->finishedEvent());
      }
      all_done.notify(sc_core::SC_ZERO_TIME);
    }
    std::vector<std::unique_ptr<StimulusDriver>>& drivers;
    sc_core::sc_event& all_done;
  } notifier("done_notifier", drivers, all_done);

  std::unique_ptr<WaveTrace> trace;
  if (!waves.vcd.empty()) {
    std::vector<hw::Pipeline*> traced;
    for (const auto& p : pipelines) traced.push_back(p.get());
    trace = std::make_unique<WaveTrace>("waves", waves.vcd, traced, waves.window, waves.sample,
                                        finished, all_done);
  }
  const auto start = std::chrono::steady_clock::now();
  sc_core::sc_start();
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.completed = finished();
  if (!run.completed) {
    const std::string blocked = hw::blockedUnitsReport();
    run.failure = watchdog.fired()
                      ? "the watchdog stopped the run: " + blocked
                      : "deadlock: no event pending with work left: " +
                            (blocked.empty() ? std::string("no unit blocked") : blocked);
  }
  run.statistics = mem::collectStatistics();
  if (trace && run.completed) {
    std::optional<TimeWindow> window;
    if (waves.frames) {
      const auto [first, last] = *waves.frames;
      window = TimeWindow{run.algorithms[0].frames[first].times.begin,
                          run.algorithms[0].frames[last].times.lighting_end};
      for (const TlmAlgorithmRun& a : run.algorithms) {
        window->begin = std::min(window->begin, a.frames[first].times.begin);
        window->end = std::max(window->end, a.frames[last].times.lighting_end);
      }
    }
    trace->finish(window);
  }
  return run;
}

}  // namespace hsvsim::testbench
