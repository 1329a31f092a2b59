#include "sweep/sweep_driver.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/input_error.h"
#include "config/input_file.h"
#include "config/json_document.h"
#include "config/pipeline_config.h"
#include "config/printable_text.h"
#include "report/exit_code.h"
#include "report/output_directory.h"
#include "report/tlm_session.h"
#include "stimuli/output_file.h"
#include "sweep/child_process.h"
#include "sweep/point_run.h"
#include "sweep/sweep_identity.h"
#include "sweep/sweep_results.h"
#include "sweep/sweep_spec.h"
#include "sweep/sweep_state.h"
#include "testbench/progress_line.h"

namespace hsvsim::sweep {

using report::kExitMismatch;
using report::kExitOk;
using report::kExitOutput;
using report::kExitUsage;

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string outDirOf(const SweepOptions& o) {
  return o.out_dir.empty() ? "out/" + fs::path(o.spec).stem().string() : o.out_dir;
}

// The sweep's index: every point with its name, its axis values and its frames.
SweepIndex indexOf(const SweepSpec& spec, const std::vector<PointIdentity>& ids) {
  SweepIndex index;
  index.spec = fs::absolute(spec.path).string();
  index.axis_keys = spec.axis_keys;
  for (const SweepPoint& p : spec.points) {
    IndexedPoint q;
    q.index = p.index;
    q.id = ids[p.index].id;
    q.axes = p.axes();
    const Json& frames = ids[p.index].inputs["frames"];
    const Json& resolution = ids[p.index].inputs["resolution"];
    if (frames.is_string()) q.frames = frames.get<std::string>();
    if (resolution.is_string()) q.resolution = resolution.get<std::string>();
    q.first_frame = p.input.has_frames ? p.input.frames.first : 0;
    for (golden::Algorithm a : p.algorithms) q.algorithms.emplace_back(golden::algorithmKey(a));
    index.points.push_back(std::move(q));
  }
  return index;
}

// "knights, cache.psv.size_bytes=4096", in the spec's order, for progress lines.
std::string pointLabel(const SweepIndex& index, const IndexedPoint& p) {
  std::string label;
  for (const std::string& k : index.axis_keys) {
    const Json& v = p.axes[k];
    const std::string value = v.is_string() ? v.get<std::string>() : v.dump();
    label += (label.empty() ? "" : ", ") + (k == "scene" ? value : k + "=" + value);
  }
  return config::printableText(label);
}

// Two points with the same inputs would share one directory: the spec names one run twice.
void checkDistinct(const SweepSpec& spec, const SweepIndex& index) {
  std::map<std::string, std::size_t> seen;
  for (const IndexedPoint& p : index.points) {
    const auto [it, fresh] = seen.emplace(p.id, p.index);
    if (!fresh) {
      throw SweepSpecError(spec.path + ": points " + std::to_string(it->second) + " (" +
                           pointLabel(index, index.points[it->second]) + ") and " +
                           std::to_string(p.index) + " (" + pointLabel(index, p) +
                           ") have the same inputs: a value is listed twice");
    }
  }
}

// A point's directory, emptied of an earlier run, for a run about to start.
fs::path freshPointDir(const std::string& dir, const IndexedPoint& point) {
  fs::path out = pointDirectory(dir, point.id);
  fs::remove_all(out);
  stimuli::makeDirectories(out.string());
  return out;
}

// A point's run that died said "running" in its status.json, and no process will change it:
// it says "failed" now, with the reason the sweep recorded.
void closeRunStatus(const fs::path& point_dir, const PointRecord& r) {
  const fs::path file = point_dir / "status.json";
  const std::optional<Json> status = readOptionalStateFile(file);
  if (!status || !status->is_object() || status->value("status", Json()) != "running") return;
  stimuli::writeFileAtomically(file.string(),
                               Json{{"command", status->value("command", Json("run"))},
                                    {"status", "failed"},
                                    {"exit_code", r.exit_code},
                                    {"error", r.error}}
                                       .dump(2) +
                                   "\n");
}

// The command that runs one point of a sweep again, into its directory, as a new shell in
// any directory runs it.
std::string pointCommand(const std::string& spec, const std::string& dir, std::size_t point) {
  return commandLine({executablePath(), "sweep", spec, "--out", fs::absolute(dir).string(),
                      "--point", std::to_string(point)});
}

// "3 of 12 done, 2 running, 1 failed" on a terminal's progress line; elsewhere a line per
// point as it ends. A failed point's reason and the command that reruns it are printed
// either way.
class SweepProgress {
 public:
  SweepProgress(const SweepIndex& index, std::size_t total, std::string spec, std::string dir)
      : index_(index), total_(total), spec_(std::move(spec)), dir_(std::move(dir)) {}

  void pointEnded(const IndexedPoint& point, const PointRecord& record, double seconds,
                  std::size_t running) {
    const bool done = record.state == PointState::Done;
    ++(done ? done_ : failed_);
    if (!done || !line_.shown()) {
      line_.breakLine();
      std::fprintf(stderr, "hsvsim: sweep point %zu (%s) %s in %.1f s\n", point.index,
                   pointLabel(index_, point).c_str(), done ? "done" : "FAILED", seconds);
      if (!done) {
        std::fprintf(stderr, "  %s\n  rerun: %s\n", config::printableText(record.error).c_str(),
                     pointCommand(spec_, dir_, point.index).c_str());
      }
      std::fflush(stderr);
    }
    if (line_.shown()) {
      line_.update("sweep " + std::to_string(done_) + " of " + std::to_string(total_) + " done, " +
                       std::to_string(running) + " running, " + std::to_string(failed_) + " failed",
                   static_cast<double>(done_ + failed_) / static_cast<double>(total_));
    }
  }

 private:
  const SweepIndex& index_;
  std::size_t total_, done_ = 0, failed_ = 0;
  std::string spec_, dir_;
  testbench::ProgressLine line_;
};

// Runs the points in child processes, at most `jobs` at once; returns how many failed. A
// termination signal stops the sweep: the running points are terminated and recorded as
// interrupted.
std::size_t runPoints(const SweepOptions& o, const std::string& dir, const SweepIndex& index,
                      const std::vector<std::size_t>& todo, TerminationSignals& signals) {
  const std::string exe = executablePath();
  const std::string spec = fs::absolute(o.spec).string();
  SweepProgress progress(index, todo.size(), spec, dir);
  std::vector<Clock::time_point> started(todo.size());
  std::size_t failed = 0;
  JobPool pool(signals, o.jobs == 0 ? 1 : o.jobs);
  auto start = [&](std::size_t k) {
    const fs::path out = freshPointDir(dir, index.points[todo[k]]);
    started[k] = Clock::now();
    return startChild({exe, "sweep", spec, "--out", fs::absolute(dir).string(), "--point",
                       std::to_string(todo[k])},
                      (out / "log.txt").string());
  };
  auto ended = [&](std::size_t k, const ChildExit& e) {
    const IndexedPoint& p = index.points[todo[k]];
    const double seconds = std::chrono::duration<double>(Clock::now() - started[k]).count();
    PointRecord r = readPointRecord(dir, p);
    if (r.state == PointState::NotRun) {
      // The point died before it could say so.
      const int signal = signals.received();
      r.state = PointState::Failed;
      r.exit_code = e.exit_code;
      r.error = signal     ? "interrupted: the sweep received signal " + std::to_string(signal)
                : e.signal ? "killed by signal " + std::to_string(e.signal)
                           : "exited " + std::to_string(e.exit_code) + " without a result";
      r.seconds = seconds;
      writePointRecord(dir, p, r);
      closeRunStatus(pointDirectory(dir, p.id), r);
    }
    failed += r.state == PointState::Done ? 0 : 1;
    progress.pointEnded(p, r, seconds, pool.running());
  };
  pool.run(todo.size(), start, ended, [] { return true; });
  return failed;
}

// The sweep.json of DIR; throws naming the option when there is none.
SweepIndex sweepIndex(const std::string& option, const std::string& dir) {
  const fs::path file = fs::path(dir) / "sweep.json";
  std::error_code error;
  if (!fs::exists(fs::symlink_status(file, error))) {
    throw config::InputError(option + " " + dir + ": no sweep.json there");
  }
  return readSweepIndex(file);
}

// The Slurm job a sweep was submitted as, when it was and its record is whole.
std::optional<std::string> slurmJob(const std::string& dir) {
  const std::optional<Json> job = readOptionalStateFile(fs::path(dir) / "slurm" / "job.json");
  if (!job || !job->is_object() || !job->contains("job_id") || !(*job)["job_id"].is_string()) {
    return std::nullopt;
  }
  const std::string id = (*job)["job_id"].get<std::string>();
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return id;
}

int sweepStatus(const std::string& dir, const SweepIndex& index) {
  std::size_t done = 0, failed = 0, missing = 0, damaged = 0;
  std::string failures;
  for (const IndexedPoint& p : index.points) {
    const PointRecord r = readPointRecord(dir, p);
    switch (r.state) {
      case PointState::NotRun:
        ++missing;
        break;
      case PointState::Done:
        ++done;
        break;
      case PointState::Failed:
        ++failed;
        failures += "  point " + std::to_string(p.index) + " (" + pointLabel(index, p) +
                    "): " + config::printableText(r.error) +
                    "\n    rerun: " + pointCommand(index.spec, dir, p.index) + "\n";
        break;
      case PointState::Damaged:
        ++damaged;
        failures += "  point " + std::to_string(p.index) + " (" + pointLabel(index, p) +
                    ") is damaged: " + r.error + "\n";
        break;
    }
  }
  std::cout << dir << ": " << index.points.size() << " points, " << done << " done, " << failed
            << " failed, " << missing << " not run";
  if (damaged > 0) std::cout << ", " << damaged << " damaged (--resume runs them again)";
  std::cout << "\n" << failures;
  const std::optional<std::string> job = slurmJob(dir);
  if (missing > 0 && job) {
    std::cout << "  submitted as Slurm job " << *job
              << "; its points not run may still be queued or running\n";
  }
  if (damaged > 0) return kExitUsage;
  return failed + missing == 0 ? kExitOk : kExitMismatch;
}

int collect(const std::string& dir) {
  const SweepIndex index = sweepIndex("--collect", dir);
  stimuli::writeFileAtomically(dir + "/results.csv", formatSweepResults(dir, index));
  stimuli::writeFileAtomically(dir + "/columns.json", formatSweepColumns(dir, index));
  const int code = sweepStatus(dir, index);
  std::cout << "results in " << dir << "/results.csv\n";
  return code;
}

// The points to run as one Slurm job array; the tasks write their own markers.
int submit(const SweepOptions& o, const std::string& dir, const SweepIndex& index,
           const std::vector<std::size_t>& todo) {
  if (todo.empty()) return collect(dir);
  SlurmArray array;
  array.executable = executablePath();
  array.spec = fs::absolute(o.spec).string();
  array.dir = fs::absolute(dir).string();
  array.name = "hsvsim-" + fs::path(o.spec).stem().string();
  array.max_running = o.jobs == 0 ? static_cast<unsigned>(todo.size()) : o.jobs;
  array.options = o.slurm_options;
  checkSlurmArray(array);
  for (std::size_t k : todo) {
    const IndexedPoint& p = index.points[k];
    freshPointDir(dir, p);
    array.points.push_back({k, p.id});
  }
  const std::string job = submitSlurmArray(array);
  stimuli::writeFileAtomically(dir + "/slurm/job.json",
                               Json{{"job_id", job}, {"points", todo}}.dump(2) + "\n");
  std::cout << dir << ": " << todo.size() << " point(s) submitted as Slurm job " << job
            << "; hsvsim sweep --status " << dir << " follows them, hsvsim sweep --collect " << dir
            << " writes results.csv\n";
  return kExitOk;
}

int drive(const SweepOptions& o) {
  const SweepSpec spec = loadSweepSpec(o.spec, config::checkParameterValue);
  PointIdentifier identifier(executableHash());
  std::vector<PointIdentity> ids;
  ids.reserve(spec.points.size());
  for (const SweepPoint& p : spec.points) {
    try {
      ids.push_back(identifier.identify(p));
    } catch (const config::InputError& e) {
      throw SweepSpecError(spec.path + ": point " + std::to_string(p.index) + ": " +
                           config::printableText(e.what()));
    }
  }
  const SweepIndex index = indexOf(spec, ids);
  checkDistinct(spec, index);
  const std::string dir = outDirOf(o);
  // Another command's results are refused unless --force; an earlier sweep's points stay, named
  // by their inputs, for --resume.
  const std::optional<report::EarlierResult> earlier =
      report::checkOutputDirectory(dir, "sweep", o.force);
  if (earlier && earlier->command != "sweep") report::replaceEarlierResult(dir, *earlier);
  stimuli::makeDirectories(dir);
  // Rows of an earlier sweep in this directory, perhaps of another spec, go before any
  // point runs: results.csv is this sweep's or none.
  fs::remove(fs::path(dir) / "results.csv");
  fs::remove(fs::path(dir) / "columns.json");
  stimuli::writeFileAtomically(dir + "/sweep.json", sweepIndexJson(index).dump(2) + "\n");
  std::vector<std::size_t> todo;
  for (const IndexedPoint& p : index.points) {
    const PointRecord r = o.resume ? readPointRecord(dir, p) : PointRecord{};
    if (r.state == PointState::Damaged) {
      std::cerr << "hsvsim: sweep: point " << p.index << " runs again: " << r.error << "\n";
    }
    if (r.state != PointState::Done) todo.push_back(p.index);
  }
  if (todo.size() < spec.points.size()) {
    std::cerr << "hsvsim: sweep: " << spec.points.size() - todo.size()
              << " point(s) already done with the same inputs\n";
  }
  if (o.slurm) return submit(o, dir, index, todo);
  TerminationSignals signals;
  const std::size_t failed = runPoints(o, dir, index, todo, signals);
  stimuli::writeFileAtomically(dir + "/results.csv", formatSweepResults(dir, index));
  stimuli::writeFileAtomically(dir + "/columns.json", formatSweepColumns(dir, index));
  if (const int signal = signals.received()) {
    std::cerr << "hsvsim: sweep stopped by signal " << signal
              << "; --resume runs what is not done\n";
    return 128 + signal;
  }
  std::cout << dir << ": " << spec.points.size() << " points, " << todo.size() << " run, " << failed
            << " failed; results in " << dir << "/results.csv\n";
  return failed == 0 ? kExitOk : kExitMismatch;
}

}  // namespace

int runSweep(const SweepOptions& o) {
  try {
    if (!o.status_dir.empty())
      return sweepStatus(o.status_dir, sweepIndex("--status", o.status_dir));
    if (!o.collect_dir.empty()) return collect(o.collect_dir);
    return o.has_point ? runPoint(o.spec, outDirOf(o), o.point) : drive(o);
  } catch (const config::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::runtime_error& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
}

}  // namespace hsvsim::sweep
