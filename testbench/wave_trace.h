#pragma once
// Waveforms of the pipelines (docs/waves.md): a VCD through SystemC's sc_trace,
// per pipeline (scope = algorithm key): each unit's state (0 idle, 1 busy, 2 stalled), the
// volume in Stage 1 and in Stage 2, delay-stream occupancy, PSV buffers locked, hits and
// misses of every cache, DRAM bytes per traffic class and row hits / misses / conflicts,
// tiles classified boundary / lit / shadow, tiles skipped by FS. The values are sampled
// every `sample` of simulated time (the units run ahead of the kernel by up to a quantum,
// so finer detail would not be real), which also bounds the file's size. An optional window
// of simulated time bounds it further: the trace is written to a scratch file
// (traceScratchPath) and copied into `path` with only the window's changes (and the values
// at its start).

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <systemc>

#include "modules/pipeline.h"

namespace hsvsim::testbench {

struct TimeWindow {
  sc_core::sc_time begin, end;
};

// Parses a time like 0, 250ns, 1.5us, 2ms or 1s; throws std::invalid_argument naming the
// option and the text otherwise.
sc_core::sc_time parseTime(const std::string& text, const std::string& option);
// Parses "T0..T1" (times as above); T1 must not be below T0.
TimeWindow parseTimeWindow(const std::string& text);

// Where SystemC writes the raw trace (it appends ".vcd"): "<path>.partial" beside a regular
// output; in the temporary directory when `path` is a device or FIFO, so that nothing is
// created beside it.
std::string traceScratchPath(const std::string& path);

class WaveTrace : public sc_core::sc_module {
 public:
  // During elaboration, before sc_start. Sampling stops once finished() holds (checked
  // when `done` is notified).
  WaveTrace(const sc_core::sc_module_name& name, std::string path,
            const std::vector<modules::Pipeline*>& pipelines, std::optional<TimeWindow> window,
            const sc_core::sc_time& sample, std::function<bool()> finished,
            const sc_core::sc_event& done);
  ~WaveTrace() override;
  WaveTrace(const WaveTrace&) = delete;
  WaveTrace& operator=(const WaveTrace&) = delete;

  // After the simulation: closes the trace and writes `path` (atomically), cropped to
  // `window` if given (else to the constructor's); throws std::runtime_error naming the
  // file on failure.
  void finish(const std::optional<TimeWindow>& window = std::nullopt);

 private:
  // A traced value and where it comes from.
  template <typename T>
  struct Probe {
    std::function<T()> source;
    T value{};
  };
  template <typename T>
  void probe(std::deque<Probe<T>>& probes, const std::string& name, std::function<T()> source,
             int width);
  // A memory port's requests in flight and last address.
  void socketProbes(const std::string& scope, const modules::MemoryPort& port);
  void sampleAll();
  void run();

  std::string path_, partial_;
  std::optional<TimeWindow> window_;
  sc_core::sc_time sample_;
  std::function<bool()> finished_;
  const sc_core::sc_event& done_;
  sc_core::sc_trace_file* file_ = nullptr;
  std::deque<Probe<unsigned char>> states_;
  std::deque<Probe<int>> ints_;
  std::deque<Probe<std::uint64_t>> counters_;
};

// Copies a VCD keeping its header, the values at `window.begin` and the changes up to
// `window.end`; the result is a VCD of its own. Throws std::runtime_error on bad input.
std::string cropVcd(const std::string& vcd, const TimeWindow& window);

}  // namespace hsvsim::testbench
