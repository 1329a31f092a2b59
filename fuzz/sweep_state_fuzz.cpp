// Fuzz target: a sweep directory's state files read back (sweep/sweep_state.h). The first
// byte picks the file the rest becomes: 0 sweep.json (then results.csv is formatted from it),
// 1 a point's point.json, 2 its stats.json. Every input is read or gives a SweepStateError
// naming the file; a damaged marker is reported as damaged.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sweep/sweep_results.h"
#include "sweep/sweep_state.h"

namespace {

namespace fs = std::filesystem;
using namespace hsvsim::sweep;

// The scratch sweep directory of this process, with one point's directory.
fs::path sweepDirectory() {
  const fs::path dir =
      fs::temp_directory_path() / ("hsvsim_fuzz_sweep_" + std::to_string(::getpid()));
  fs::create_directories(dir / "points" / "0123456789abcdef");
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const fs::path dir = sweepDirectory();
  IndexedPoint point;
  point.id = "0123456789abcdef";
  point.algorithms = {"h"};
  const char* names[] = {"sweep.json", "point.json", "stats.json"};
  const int which = data[0] % 3;
  const fs::path file = which == 0 ? dir / names[0] : pointDirectory(dir, point.id) / names[which];
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    if (which == 0) {
      (void)formatSweepResults(dir, readSweepIndex(file));
    } else if (which == 1) {
      (void)readPointRecord(dir, point);
    } else {
      (void)readPointStats(dir, point);
    }
  } catch (const SweepStateError&) {
  }
  return 0;
}
