#pragma once
// A sweep directory's state files (docs/cli.md, "The sweep directory"), read back as input:
// sweep.json (the index of every point), each point's point.json (its marker) and stats.json.
// Each is read only when it is a regular file within kMaxStateFileBytes, and every field
// the sweep uses is type- and range-checked; a damaged file is an error that names the file
// and the field. A done point's marker records the size and SHA-256 of its stats.json, so a
// stats.json truncated, edited or deleted since is found, and the point is run again by
// --resume.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/input_error.h"

namespace hsvsim::sweep {

// A state file that is not what the sweep wrote; the message names the file and the field.
class SweepStateError : public config::InputError {
 public:
  using config::InputError::InputError;
};

// sweep.json and a point's stats.json: the largest a 100,000-point index or a
// 100,000-frame point comes near (docs/limits.md); point.json holds a few fields.
inline constexpr std::uint64_t kMaxStateFileBytes = 512ull << 20;
inline constexpr std::uint64_t kMaxMarkerFileBytes = 1ull << 20;

// One point of sweep.json.
// nlohmann::json's move asserts its invariant, which clang-tidy reads as a possible throw.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct IndexedPoint {
  std::size_t index = 0;
  std::string id;       // 16 lowercase hexadecimal digits: its directory's name
  nlohmann::json axes;  // {"axis key": number, string or boolean}
  std::string frames;   // "A..B", empty for the scene's own
  std::uint64_t first_frame = 0;
  std::string resolution;  // "WxH", empty for the scene's own
  std::vector<std::string> algorithms;
};

struct SweepIndex {
  std::string spec;  // the spec's absolute path
  std::vector<std::string> axis_keys;
  std::vector<IndexedPoint> points;  // every point, or the one asked for
  std::size_t point_count = 0;       // the points sweep.json holds
};

// Whether `id` has the form of a point's name.
bool isPointId(const std::string& id);

// <dir>/points/<id>.
std::filesystem::path pointDirectory(const std::filesystem::path& dir, const std::string& id);

// sweep.json as the driver writes it, and read back; throws SweepStateError. With `only`,
// the other points are skipped as they are parsed (a point's process needs its own entry of
// an index that may hold 100,000), and the index holds that point alone.
nlohmann::json sweepIndexJson(const SweepIndex& index);
SweepIndex readSweepIndex(const std::filesystem::path& file,
                          std::optional<std::size_t> only = std::nullopt);

enum class PointState { NotRun, Done, Failed, Damaged };

// "done", "failed", "not run", "damaged": point.json's status and results.csv's.
const char* pointStateName(PointState s);

struct PointRecord {
  PointState state = PointState::NotRun;
  int exit_code = 0;
  std::string error;   // a failed point's reason; a damaged one's damage, naming the file
  double seconds = 0;  // wall-clock time of the point's run
  // The hsvsim that ran the point (config/build_info.h); empty in markers written before
  // points carried it.
  std::string version, commit;
};

// The point's point.json, and for a done point its stats.json checked against the size and
// SHA-256 the marker recorded: a file that is not the point's own is Damaged, with the
// reason.
PointRecord readPointRecord(const std::filesystem::path& dir, const IndexedPoint& point);

// Writes the point's point.json; a done point's records its stats.json's size and SHA-256.
void writePointRecord(const std::filesystem::path& dir, const IndexedPoint& point,
                      const PointRecord& record);

// A done point's stats.json with every field that results.csv reads checked: per algorithm
// its verdict, what bound it, and its statistics, each named as a results.csv column can be,
// with a value per frame (as many as the other statistics have) and a total, all finite
// numbers in 0..1e18. Throws SweepStateError naming the file and the field.
nlohmann::ordered_json readPointStats(const std::filesystem::path& dir, const IndexedPoint& point);

// A stats.json of `run` or `golden` (docs/cli.md, "stats.json"), checked: its model, frames
// and algorithms, every statistic with a value for each frame; a TLM run's timing mode,
// verdicts and bounds. Damage is a SweepStateError naming the file and field.
nlohmann::ordered_json readStatsFile(const std::filesystem::path& file);

// Each frame's simulated time (ns) from an algorithm's statistics in a stats.json: the sum of
// its passes' (simulated_time.*), as report/bottleneck.h adds up a run's own.
std::vector<double> frameTimesNs(const nlohmann::ordered_json& statistics);

// Why the run in `dir` (a sweep point's, a bottleneck rerun's) failed: its status.json's
// error, else the last error line of its log.txt; empty when neither says.
std::string runDirectoryError(const std::filesystem::path& dir);

// A JSON file the sweep or a point wrote (status.json, slurm/job.json) when it is a readable
// regular file holding JSON; nullopt otherwise, for files whose absence is no damage.
std::optional<nlohmann::json> readOptionalStateFile(const std::filesystem::path& file);

}  // namespace hsvsim::sweep
