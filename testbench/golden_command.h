#pragma once
// `hsvsim golden`: a stream (a file or the built-in default) through the golden model,
// with the report on stdout and images, stats.json and report files under --out.

#include <cstdint>
#include <string>
#include <vector>

#include "golden/algorithm.h"
#include "golden/depth_bounds_test.h"
#include "testbench/exit_code.h"
#include "testbench/frame_source.h"

namespace hsvsim::testbench {

struct GoldenCommandOptions {
  InputOptions input;
  std::vector<golden::Algorithm> algorithms{golden::kAllAlgorithms.begin(),
                                            golden::kAllAlgorithms.end()};
  std::uint32_t tile_size = 8;
  double z_compression = 0.5;
  std::string depth_bounds_test = "tile";  // DB: tile or pixel
  std::string out_dir = "out";
  bool images = true;
};

int runGoldenCommand(const GoldenCommandOptions& options);

}  // namespace hsvsim::testbench
