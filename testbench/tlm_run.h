#pragma once
// Runs frames through the TLM model: one pipeline per algorithm, all in one elaboration
// and one simulation (SystemC allows one per process), each with its own memory system.
// Per frame and algorithm the sink gets the finished frame; the run returns, per frame, the
// times, the memory traffic and every module's statistics, read at the frame's end.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/pipeline_config.h"
#include "golden/algorithm.h"
#include "golden/frame.h"
#include "modules/debug_hooks.h"
#include "modules/pipeline_tokens.h"
#include "testbench/wave_trace.h"
#include "tlm/statistics.h"
#include "tlm/traffic_statistics.h"

namespace hsvsim::testbench {

struct TlmFrame {
  golden::Counters counters;
  modules::FrameTimes times;
  std::uint64_t volumes_overflowed = 0;
  mem::TrafficBytes dram_read{}, dram_written{};  // bytes at the DRAM, by traffic class
  // Every module of the pipeline with its values over this frame, named relative to the
  // pipeline ("stage2", "memory.dram").
  std::vector<mem::SourceStatistics> statistics;
};

struct TlmAlgorithmRun {
  golden::Algorithm algorithm;
  std::vector<TlmFrame> frames;
  // The pipeline's units in pipeline order, by module name ("stage2"); its modules'
  // statistics are under "<algorithm key>.<unit>".
  std::vector<std::string> units;
};

struct TlmRun {
  std::vector<TlmAlgorithmRun> algorithms;
  bool completed = false;
  std::string failure;  // why the run did not complete (watchdog, deadlock)
  double wall_seconds = 0;
  // With hooks.rtl_coverage: Verilator's coverage data of the RTL blocks
  // (rtl/code_coverage_data.h), read while the blocks it counts in still exist.
  std::string rtl_coverage;
};

// Called in simulation, per frame and algorithm, with the finished frame.
using TlmFrameSink =
    std::function<void(std::size_t frame, golden::Algorithm, const modules::FrameWork&)>;

// Waveforms of a run (testbench/wave_trace.h): none when vcd is empty. The file covers
// the whole run, a window of simulated time, or the frames at positions
// [first_frame, last_frame] of the run (from the first pipeline's start of the first to
// the last pipeline's end of the last).
struct WaveOptions {
  std::string vcd;
  sc_core::sc_time sample{10, sc_core::SC_US};  // sampling period of the values
  std::optional<TimeWindow> window;
  std::optional<std::pair<std::size_t, std::size_t>> frames;
};

// Elaborates and simulates; call once per process. Throws config::ConfigError when the
// configuration does not fit the frames, std::invalid_argument when frames differ in size,
// std::runtime_error when the VCD cannot be written. `hooks`: the fault and the trace the
// run arms in every pipeline (modules/debug_hooks.h).
TlmRun runTlmModel(const std::vector<golden::Frame>& frames,
                   const std::vector<golden::Algorithm>& algorithms,
                   const config::PipelineConfig& config, const TlmFrameSink& sink = {},
                   const WaveOptions& waves = {}, const modules::DebugHooks& hooks = {});

// A statistic of one of the pipeline's modules ("memory.dram", "data_bus_busy") over the
// algorithm's run, from its frames' values by its kind; 0 when the pipeline has none.
double runStatistic(const TlmAlgorithmRun& run, const std::string& module, const std::string& name);

}  // namespace hsvsim::testbench
