#pragma once
// Waveforms of the pipelines (DESIGN 4.3, docs/waves.md): a VCD through SystemC's sc_trace,
// per pipeline (scope = algorithm key): each unit's state (0 idle, 1 busy, 2 stalled), the
// volume in Stage 1 and in Stage 2, delay-stream occupancy, PSV buffers locked, hits and
// misses of every cache, DRAM bytes per traffic class and row hits / misses per channel,
// tiles classified boundary / lit / shadow, tiles skipped by FS. An optional window of
// simulated time bounds the file: the trace is written to "<path>.partial.vcd" and copied
// into `path` with only the window's changes (and the values at its start).

#include <optional>
#include <string>
#include <vector>

#include <systemc>

#include "modules/pipeline.h"

namespace hsvsim::testbench {

struct TimeWindow {
  sc_core::sc_time begin, end;
};

// Parses "T0..T1" with times like 0, 250ns, 1.5us, 2ms or 1s; T1 must not be below T0.
// Throws std::invalid_argument with a message naming the text otherwise.
TimeWindow parseTimeWindow(const std::string& text);

class WaveTrace {
 public:
  // During elaboration, before sc_start.
  WaveTrace(std::string path, const std::vector<hw::Pipeline*>& pipelines,
            std::optional<TimeWindow> window);
  ~WaveTrace();
  WaveTrace(const WaveTrace&) = delete;
  WaveTrace& operator=(const WaveTrace&) = delete;

  // After the simulation: closes the trace and writes `path` (atomically), cropped to
  // `window` if given (else to the constructor's); throws std::runtime_error naming the
  // file on failure.
  void finish(const std::optional<TimeWindow>& window = std::nullopt);

 private:
  std::string path_, partial_;
  std::optional<TimeWindow> window_;
  sc_core::sc_trace_file* file_ = nullptr;
};

// Copies a VCD keeping its header, the values at `window.begin` and the changes up to
// `window.end`; the result is a VCD of its own. Throws std::runtime_error on bad input.
std::string cropVcd(const std::string& vcd, const TimeWindow& window);

}  // namespace hsvsim::testbench
