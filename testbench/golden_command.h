#pragma once
// `hsvsim golden`: a stream (a file or the built-in default) through the golden model,
// with the report on stdout and images, stats.json and report files under --out.

#include <cstdint>
#include <string>
#include <vector>

#include "golden/algorithm.h"

namespace hsvsim::testbench {

// An inclusive range of frame indices, "A..B" on the command line.
struct FrameRange {
  std::uint32_t first = 0, last = 0;
};

// Parses "A..B" or "A"; false with a message on stderr otherwise.
bool parseFrameRange(const std::string& text, FrameRange& out);

// The scene `hsvsim` runs when given neither a stream nor a scene.
inline constexpr const char* kDefaultScene = "knights";

struct GoldenCommandOptions {
  std::string stream;  // a stream file, instead of a scene
  std::string scene;   // a scene file or built-in scene name; empty: kDefaultScene
  bool has_frames = false;
  FrameRange frames;
  std::vector<golden::Algorithm> algorithms{golden::kAllAlgorithms.begin(),
                                            golden::kAllAlgorithms.end()};
  std::uint32_t tile_size = 8;
  double z_compression = 0.5;
  std::string out_dir = "out";
  bool images = true;
};

// Exit codes of the command line (docs/cli.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitMismatch = 1,  // an algorithm's shadow mask differs from BF's
  kExitUsage = 2,     // bad arguments or malformed input
  kExitOutput = 3,    // an output could not be written
};

int runGoldenCommand(const GoldenCommandOptions& options);

}  // namespace hsvsim::testbench
