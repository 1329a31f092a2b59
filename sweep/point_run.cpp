#include "sweep/point_run.h"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "config/input_error.h"
#include "config/pipeline_config.h"
#include "report/exit_code.h"
#include "report/tlm_session.h"
#include "stimuli/output_file.h"
#include "sweep/bottleneck_study.h"
#include "sweep/sweep_spec.h"
#include "sweep/sweep_state.h"

namespace hsvsim::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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
  // A point is one job of the sweep's: its reruns go one at a time.
  if (point.bottleneck)
    run.bottleneck = bottleneckStudyRunner({point.input, point.algorithms, 1, true});
  const auto start = Clock::now();
  const int code = report::runTlmSession(run);
  std::cerr.flush();
  PointRecord record;
  record.state = code == report::kExitOk ? PointState::Done : PointState::Failed;
  record.exit_code = code;
  record.error = code == report::kExitOk ? "" : runDirectoryError(out);
  record.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  stimuli::makeDirectories(out.string());
  writePointRecord(dir, p, record);
  return code;
}

}  // namespace hsvsim::sweep
