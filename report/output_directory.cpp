#include "report/output_directory.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config/input_error.h"
#include "config/input_file.h"

namespace hsvsim::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Every entry an hsvsim command writes into its output directory, apart from the images'
// frame_NNNN directories: run, golden and verify, and a sweep's own files.
const char* const kOutputNames[] = {
    "status.json",      "config.json", "report.txt",   "report.csv",    "stats.json",
    "wall_time.json",   "trace.csv",   "summary.json", "coverage.json", "coverage.txt",
    "rtl_coverage.txt", "bottleneck",  "failures",     "running",       "sweep.json",
    "results.csv",      "points",      "slurm"};

// Bounds status.json's read: a few fields and the outputs' names.
constexpr std::uint64_t kMaxStatusBytes = 1ull << 20;

std::vector<std::string> outputNamesIn(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    if (isOutputName(name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// status.json's command and outputs; a file hsvsim did not write is an error naming it.
EarlierResult statusResult(const fs::path& dir) {
  const fs::path file = dir / "status.json";
  Json status;
  try {
    status = Json::parse(config::readInputFile(file.string(), kMaxStatusBytes));
  } catch (const std::exception&) {
    status = nullptr;
  }
  if (!status.is_object() || !status.contains("command") || !status["command"].is_string()) {
    throw config::InputError(dir.string() +
                             ": holds a status.json that hsvsim did not write; "
                             "choose another --out, or remove it");
  }
  EarlierResult r{status["command"].get<std::string>(), {}};
  if (status.contains("outputs") && status["outputs"].is_array()) {
    for (const Json& name : status["outputs"]) {
      if (name.is_string() && isOutputName(name.get<std::string>())) {
        r.outputs.push_back(name.get<std::string>());
      }
    }
  } else {
    r.outputs = outputNamesIn(dir);
  }
  return r;
}

}  // namespace

bool isOutputName(const std::string& name) {
  if (std::find(std::begin(kOutputNames), std::end(kOutputNames), name) != std::end(kOutputNames)) {
    return true;
  }
  // An image directory: frame_ and the frame's index, four digits or more.
  const std::string prefix = "frame_";
  return name.size() >= prefix.size() + 4 && name.compare(0, prefix.size(), prefix) == 0 &&
         std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::optional<EarlierResult> earlierResult(const fs::path& dir) {
  std::error_code error;
  if (fs::exists(fs::symlink_status(dir / "status.json", error))) return statusResult(dir);
  if (fs::exists(fs::symlink_status(dir / "sweep.json", error))) {
    return EarlierResult{"sweep", outputNamesIn(dir)};
  }
  return std::nullopt;
}

std::optional<EarlierResult> checkOutputDirectory(const fs::path& dir, const std::string& command,
                                                  bool force) {
  std::optional<EarlierResult> earlier = earlierResult(dir);
  if (earlier && earlier->command != command && !force) {
    throw config::InputError("--out " + dir.string() + ": holds the results of `hsvsim " +
                             earlier->command + "`; choose another directory, or --force to " +
                             "replace them");
  }
  return earlier;
}

void replaceEarlierResult(const fs::path& dir, const EarlierResult& earlier) {
  std::size_t removed = 0;
  for (const std::string& name : earlier.outputs) {
    std::error_code error;
    removed += fs::remove_all(dir / name, error) > 0 ? 1 : 0;
    if (error) {
      throw std::runtime_error((dir / name).string() + ": cannot be removed: " + error.message());
    }
  }
  if (removed > 0) {
    std::cerr << "hsvsim: replacing the results of an earlier `hsvsim " << earlier.command
              << "` in " << dir.string() << "\n";
  }
}

void takeOutputDirectory(const fs::path& dir, const std::string& command, bool force) {
  if (const std::optional<EarlierResult> earlier = checkOutputDirectory(dir, command, force)) {
    replaceEarlierResult(dir, *earlier);
  }
}

std::vector<std::string> outputsWrittenSince(const fs::path& dir, fs::file_time_type since) {
  std::vector<std::string> names;
  for (const std::string& name : outputNamesIn(dir)) {
    std::error_code error;
    const fs::file_time_type written = fs::last_write_time(dir / name, error);
    if (!error && written >= since) names.push_back(name);
  }
  return names;
}

}  // namespace hsvsim::report
