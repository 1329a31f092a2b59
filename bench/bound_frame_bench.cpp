// One synthetic frame of large casters (stimuli::largeCasterOptions) through the TLM model
// with BF, under `key=value` settings: prints the report's "bound by" line, the shadow
// pass's simulated time and the caches' and the DRAM's counts. The figures of
// docs/dram.md ("Address mapping") and docs/hardware.md ("Timing") come from it
// (bench/bound_frame.sh).
// Usage: bound_frame_bench WIDTH HEIGHT CASTERS [key=value]...

#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "config/parameter_table.h"
#include "report/tlm_report.h"
#include "stimuli/procedural_stream.h"
#include "testbench/tlm_run.h"

using namespace hsvsim;
using testbench::runStatistic;

int sc_main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s WIDTH HEIGHT CASTERS [key=value]...\n", argv[0]);
    return 2;
  }
  config::PipelineConfig config;
  for (int i = 4; i < argc; ++i) {
    const std::string kv = argv[i];
    const std::size_t eq = kv.find('=');
    const config::Parameter* p =
        eq == std::string::npos ? nullptr : config::findParameter(kv.substr(0, eq));
    const nlohmann::json value =
        p ? nlohmann::json::parse(kv.substr(eq + 1), nullptr, false) : nlohmann::json();
    if (!p || value.is_discarded()) {
      std::fprintf(stderr, "not a setting: %s (values are JSON: strings in quotes)\n", argv[i]);
      return 2;
    }
    p->read(value, config);
  }
  const auto frame = stimuli::makeProceduralFrame(stimuli::largeCasterOptions(
      static_cast<std::uint32_t>(std::atoi(argv[1])),
      static_cast<std::uint32_t>(std::atoi(argv[2])), std::atoi(argv[3])));
  const testbench::TlmRun run =
      testbench::runTlmModel({frame}, {golden::Algorithm::BruteForce}, config);
  if (!run.completed) {
    std::fprintf(stderr, "run failed: %s\n", run.failure.c_str());
    return 1;
  }
  report::TlmReportInput in;
  in.config = &config;
  in.run = &run;
  const testbench::TlmAlgorithmRun& bf = run.algorithms[0];
  const auto& f = bf.frames[0];
  std::printf("bound by %s\n", report::boundOf(in, 0).text().c_str());
  std::printf("shadow pass %.3f ms, %llu pixels, %llu pairs\n",
              (f.times.shadow_end - f.times.prepass_end).to_seconds() * 1e3,
              static_cast<unsigned long long>(f.counters.shadow_pixels_processed),
              static_cast<unsigned long long>(f.counters.triangle_tiles_visited));
  for (const char* cache : {"z_cache", "stencil_cache"}) {
    const std::string m = std::string("memory.") + cache;
    std::printf("%s: read hits %.0f, read misses %.0f\n", cache, runStatistic(bf, m, "read_hits"),
                runStatistic(bf, m, "read_misses"));
  }
  std::printf("dram: row hits %.0f, misses %.0f, conflicts %.0f\n",
              runStatistic(bf, "memory.dram", "row_hits"),
              runStatistic(bf, "memory.dram", "row_misses"),
              runStatistic(bf, "memory.dram", "row_conflicts"));
  return 0;
}
