#pragma once
// Two runs compared (`hsvsim diff A B`, docs/cli.md "Comparing two runs"): two run
// directories of `run` or `golden` (their stats.json), or two sweep directories (their points
// paired by id, each pair's stats.json compared). Every value is compared: two runs'
// config.json key by key, the inputs a stats.json names, each algorithm's verdict and bound,
// and every statistic (counters, traffic classes, unit statistics) frame by frame, numbers
// equal within a relative tolerance.

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace hsvsim::sweep {

struct DiffOptions {
  // Two numbers are equal when |a - b| <= tolerance * max(|a|, |b|); 0 asks for equality.
  double tolerance = 0;
  // Frames named in a statistic's line before "and N more".
  std::size_t frames_shown = 4;
};

struct DiffResult {
  std::string text;  // one line per difference
  std::uint64_t compared = 0, differing = 0;
  bool equal() const { return differing == 0; }
};

// Two stats.json documents (as sweep/sweep_state.h's readStatsFile checks them); `label`
// starts each line (a sweep point's name, or empty).
void diffStats(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b,
               const std::string& label, const DiffOptions& options, DiffResult& result);

// Two run directories or two sweep directories (a sweep.json in both). Throws
// config::InputError when they are neither, or one of each; SweepStateError when a file is
// damaged, naming it.
DiffResult diffResults(const std::filesystem::path& a, const std::filesystem::path& b,
                       const DiffOptions& options);

}  // namespace hsvsim::sweep
