#pragma once
// A session of the golden model, what `hsvsim golden` does: a stream or a scene through the
// golden model, with the report on stdout and images, stats.json and report files under the
// output directory; returns the exit code (report/exit_code.h).

#include <cstdint>
#include <string>
#include <vector>

#include "config/pipeline_config.h"
#include "golden/algorithm.h"
#include "golden/depth_bounds_test.h"
#include "testbench/frame_source.h"

namespace hsvsim::report {

struct GoldenSessionOptions {
  testbench::InputOptions input;
  std::vector<golden::Algorithm> algorithms{golden::kAllAlgorithms.begin(),
                                            golden::kAllAlgorithms.end()};
  // The TLM model's defaults (config/pipeline_config.h), so that both models default alike.
  std::uint32_t tile_size = config::FrameParams{}.tile_size;
  double z_compression = config::ZParams{}.compression;
  bool force = false;  // replace another command's results in out_dir (report/output_directory.h)
  std::string depth_bounds_test{
      // DB: tile or pixel
      golden::depthBoundsTestName(config::Stage2Params{}.depth_bounds_test)};
  std::string out_dir = "out";
  bool images = true;
  bool quiet = false;  // no progress on stderr (there is none either when it is no terminal)
};

int runGoldenSession(const GoldenSessionOptions& options);

}  // namespace hsvsim::report
