#include "sweep/point_run.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/input_error.h"
#include "config/input_file.h"
#include "config/pipeline_config.h"
#include "report/exit_code.h"
#include "report/tlm_session.h"
#include "stimuli/output_file.h"
#include "sweep/sweep_spec.h"
#include "sweep/sweep_state.h"

namespace hsvsim::sweep {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The run's error, from its status file, else the last "hsvsim:" line of its log.
std::string pointError(const fs::path& dir) {
  const std::optional<Json> status = readOptionalStateFile(dir / "status.json");
  if (status && status->is_object() && status->contains("error") &&
      (*status)["error"].is_string()) {
    return (*status)["error"].get<std::string>();
  }
  std::string log;
  try {
    log = config::readInputFile((dir / "log.txt").string(), kMaxStateFileBytes);
  } catch (const config::InputError&) {
    return {};
  }
  std::istringstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("hsvsim: ", 0) == 0 && line.rfind("hsvsim: warning", 0) != 0)
      last = line.substr(8);
  }
  return last;
}

}  // namespace

int runPoint(const std::string& spec_path, const std::string& dir, std::size_t index_of_point) {
  const SweepIndex index = readSweepIndex(fs::path(dir) / "sweep.json", index_of_point);
  const SweepSpec spec = loadSweepPoint(spec_path, index_of_point, config::checkParameterValue);
  const IndexedPoint& p = index.points.front();
  const SweepPoint& point = spec.points.front();
  if (spec.point_count != index.point_count || point.axes() != p.axes) {
    throw config::InputError("--point " + std::to_string(index_of_point) + ": " + spec_path +
                             " changed since " + dir +
                             "/sweep.json was written; run the sweep "
                             "again");
  }
  const fs::path out = pointDirectory(dir, p.id);
  report::TlmSessionOptions run;
  run.input = point.input;
  run.algorithms = point.algorithms;
  run.out_dir = out.string();
  run.images = false;
  run.quiet = true;
  run.config_document = point.config_document;
  const auto start = Clock::now();
  const int code = report::runTlmSession(run);
  std::cerr.flush();
  PointRecord record;
  record.state = code == report::kExitOk ? PointState::Done : PointState::Failed;
  record.exit_code = code;
  record.error = code == report::kExitOk ? "" : pointError(out);
  record.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  stimuli::makeDirectories(out.string());
  writePointRecord(dir, p, record);
  return code;
}

}  // namespace hsvsim::sweep
