#pragma once
// A session of the TLM model, what `hsvsim run` and `hsvsim check` do (docs/cli.md) and
// each sweep point runs: frames through the TLM model for a set of algorithms, every frame
// checked against the golden model by the scoreboard. A run prints the report and writes
// report.txt, report.csv, stats.json and the frame images under its output directory; a
// check prints the verdicts only. Both return an exit code (report/exit_code.h), non-zero
// unless every frame of every algorithm is bit-exact.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "golden/algorithm.h"
#include "report/bottleneck.h"
#include "testbench/frame_source.h"

namespace hsvsim::report {

struct TlmSessionOptions {
  testbench::InputOptions input;
  std::string config_file;            // JSON; empty: defaults
  nlohmann::json config_document;     // when not null: the configuration, not config_file
  std::vector<std::string> settings;  // key=value overrides
  std::vector<golden::Algorithm> algorithms{golden::kAllAlgorithms.begin(),
                                            golden::kAllAlgorithms.end()};
  std::string out_dir = "out";
  bool images = true;
  bool has_images_frame = false;
  std::uint32_t images_frame = 0;  // frame index of the images; default the run's middle one
  bool check_only = false;
  bool quiet = false;      // no progress on stderr (there is none either when it is no terminal)
  std::string vcd;         // waveform file; empty: none
  std::string vcd_window;  // "T0..T1"; empty: the whole run
  std::string vcd_sample;  // sampling period, e.g. "1us"; empty: WaveOptions' default
  bool has_vcd_frames = false;
  testbench::FrameRange vcd_frames;  // frame indices of the input
  std::string inject;                // a fault to arm (tlm/fault.h); empty: none
  std::string coverage;       // where to write the functional coverage (JSON); empty: nowhere
  std::string rtl_coverage;   // where to write the RTL blocks' Verilator code coverage; empty:
                              // nowhere, and the blocks run without it
  std::string trace_tile;     // "X,Y": trace that tile (docs/verification.md)
  std::string trace_address;  // "A..B" or "A" (decimal or 0x hex): trace those bytes
  std::string trace_csv;      // where the trace goes; empty: <out>/trace.csv (run only)
  bool force = false;  // replace another command's results in out_dir (report/output_directory.h)
  // When set (run only): the bottleneck study, made once the run's configuration is written
  // and before its own frames, whose reruns the report's "bound by" then reads.
  BottleneckStudyRunner bottleneck;
};

int runTlmSession(const TlmSessionOptions& options);

}  // namespace hsvsim::report
