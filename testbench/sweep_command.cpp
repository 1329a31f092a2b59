#include "testbench/sweep_command.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stimuli/input_error.h"
#include "testbench/child_process.h"
#include "testbench/exit_code.h"
#include "testbench/output_file.h"
#include "testbench/run_command.h"
#include "testbench/sweep_identity.h"
#include "testbench/sweep_results.h"
#include "testbench/sweep_spec.h"

namespace hsvsim::testbench {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string outDirOf(const SweepCommandOptions& o) {
  return o.out_dir.empty() ? "out/" + fs::path(o.spec).stem().string() : o.out_dir;
}

fs::path pointDir(const std::string& dir, const std::string& id) {
  return fs::path(dir) / "points" / id;
}

// {"axis key": value} of a point.
Json axesOf(const SweepPoint& p) {
  Json axes = Json::object();
  for (const auto& [k, v] : p.axis_values) axes[k] = v;
  return axes;
}

// The sweep's index: every point with its name, its axis values and its frames.
Json indexOf(const SweepSpec& spec, const std::vector<PointIdentity>& ids) {
  Json points = Json::array();
  for (const SweepPoint& p : spec.points) {
    Json algorithms = Json::array();
    for (golden::Algorithm a : p.algorithms)
      algorithms.push_back(std::string(golden::algorithmKey(a)));
    points.push_back({{"index", p.index},
                      {"id", ids[p.index].id},
                      {"axes", axesOf(p)},
                      {"frames", ids[p.index].inputs["frames"]},
                      {"first_frame", p.input.has_frames ? p.input.frames.first : 0},
                      {"resolution", ids[p.index].inputs["resolution"]},
                      {"algorithms", algorithms}});
  }
  return {{"spec", fs::absolute(spec.path).string()},
          {"axis_keys", spec.axis_keys},
          {"points", points}};
}

// "knights, cache.psv.size_bytes=4096", in the spec's order, for progress lines.
std::string pointLabel(const Json& index, const Json& p) {
  std::string label;
  for (const Json& key : index["axis_keys"]) {
    const std::string k = key.get<std::string>();
    const Json& v = p["axes"][k];
    const std::string value = v.is_string() ? v.get<std::string>() : v.dump();
    label += (label.empty() ? "" : ", ") + (k == "scene" ? value : k + "=" + value);
  }
  return label;
}

// The run's error, from its status file, else the last "hsvsim:" line of its log.
std::string pointError(const fs::path& dir) {
  const Json status = readSweepFile(dir / "status.json");
  if (status.is_object() && status.contains("error")) return status["error"].get<std::string>();
  std::ifstream log(dir / "log.txt");
  std::string line, last;
  while (std::getline(log, line)) {
    if (line.rfind("hsvsim: ", 0) == 0 && line.rfind("hsvsim: warning", 0) != 0)
      last = line.substr(8);
  }
  return last;
}

void writeMarker(const fs::path& dir, const Json& point, const std::string& status, int exit_code,
                 const std::string& error, double seconds) {
  writeFileAtomically((dir / "point.json").string(), Json{{"index", point["index"]},
                                                          {"id", point["id"]},
                                                          {"status", status},
                                                          {"exit_code", exit_code},
                                                          {"error", error},
                                                          {"seconds", seconds}}
                                                             .dump(2) +
                                                         "\n");
}

// A point's directory, emptied of an earlier run, for a run about to start.
fs::path freshPointDir(const std::string& dir, const Json& point) {
  fs::path out = pointDir(dir, point["id"].get<std::string>());
  fs::remove_all(out);
  makeDirectories(out.string());
  return out;
}

bool isDone(const std::string& dir, const Json& point) {
  const Json marker = readSweepFile(pointDir(dir, point["id"].get<std::string>()) / "point.json");
  return marker.is_object() && marker.value("status", "") == "done" && marker["id"] == point["id"];
}

// One point in this process: the run into its directory, then its marker.
int runPoint(const SweepCommandOptions& o) {
  const std::string dir = outDirOf(o);
  const Json index = readSweepFile(fs::path(dir) / "sweep.json");
  const SweepSpec spec = loadSweepSpec(o.spec);
  if (!index.is_object() || o.point >= spec.points.size() || o.point >= index["points"].size()) {
    std::cerr << "hsvsim: --point " << o.point << ": not a point of " << dir << "/sweep.json\n";
    return kExitUsage;
  }
  const Json& p = index["points"][o.point];
  const SweepPoint& point = spec.points[o.point];
  if (axesOf(point) != p["axes"]) {
    std::cerr << "hsvsim: --point " << o.point << ": " << o.spec << " changed since " << dir
              << "/sweep.json was written; run the sweep again\n";
    return kExitUsage;
  }
  const fs::path out = pointDir(dir, p["id"].get<std::string>());
  RunCommandOptions run;
  run.input = point.input;
  run.algorithms = point.algorithms;
  run.out_dir = out.string();
  run.images = false;
  run.quiet = true;
  run.config_document = point.config_document;
  const auto start = Clock::now();
  const int code = runTlmCommand(run);
  std::cerr.flush();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  makeDirectories(out.string());
  writeMarker(out, p, code == kExitOk ? "done" : "failed", code,
              code == kExitOk ? "" : pointError(out), seconds);
  return code;
}

// "3 of 12 done, 2 running, 1 failed, about 40 s left" on a terminal, rewritten in place.
class SweepProgress {
 public:
  SweepProgress(const Json& index, std::size_t total)
      : index_(index), total_(total), terminal_(::isatty(2)) {}

  void pointEnded(const Json& point, bool done, double seconds, std::size_t running) {
    ++(done ? done_ : failed_);
    if (terminal_) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
      const std::size_t finished = done_ + failed_;
      const double left =
          elapsed * static_cast<double>(total_ - finished) / static_cast<double>(finished);
      std::fprintf(stderr,
                   "\rhsvsim: sweep %zu of %zu done, %zu running, %zu failed, about %.0f s left  ",
                   done_, total_, running, failed_, left);
    } else {
      std::fprintf(stderr, "hsvsim: sweep point %s (%s) %s in %.1f s\n",
                   point["index"].dump().c_str(), pointLabel(index_, point).c_str(),
                   done ? "done" : "FAILED", seconds);
    }
    std::fflush(stderr);
  }
  void finish() {
    if (terminal_ && done_ + failed_ > 0) std::fprintf(stderr, "\n");
  }

 private:
  const Json& index_;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool terminal_;
  Clock::time_point start_ = Clock::now();
};

struct PointsRun {
  std::size_t failed = 0;
  int signal = 0;  // the termination signal that stopped the sweep, 0 when none did
};

// Runs the points in child processes, at most `jobs` at once. A termination signal stops
// the sweep: the running points are terminated and recorded as interrupted.
PointsRun runPoints(const SweepCommandOptions& o, const std::string& dir, const Json& index,
                    const std::vector<std::size_t>& todo) {
  const TerminationSignals signals;
  const std::string exe = executablePath();
  const std::string spec = fs::absolute(o.spec).string();
  SweepProgress progress(index, todo.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  const unsigned jobs = o.jobs == 0 ? 1 : o.jobs;
  std::size_t next = 0;
  PointsRun result;
  while (next < todo.size() || !running.empty()) {
    if (signals.received() && !result.signal) {
      result.signal = signals.received();
      next = todo.size();
      for (const auto& [pid, point] : running) ::kill(pid, SIGTERM);
    }
    while (next < todo.size() && running.size() < jobs) {
      const fs::path out = freshPointDir(dir, index["points"][todo[next]]);
      const pid_t pid = startChild({exe, "sweep", spec, "--out", fs::absolute(dir).string(),
                                    "--point", std::to_string(todo[next])},
                                   (out / "log.txt").string());
      running[pid] = {todo[next], Clock::now()};
      ++next;
    }
    const std::optional<ChildExit> exit = waitForChild();
    if (!exit) continue;
    const ChildExit& e = *exit;
    const auto it = running.find(e.pid);
    if (it == running.end()) continue;
    const Json& p = index["points"][it->second.first];
    const double seconds = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    const fs::path out = pointDir(dir, p["id"].get<std::string>());
    if (!readSweepFile(out / "point.json").is_object()) {
      // The point died before it could say so.
      writeMarker(out, p, "failed", e.exit_code,
                  result.signal
                      ? "interrupted: the sweep received signal " + std::to_string(result.signal)
                  : e.signal ? "killed by signal " + std::to_string(e.signal)
                             : "exited " + std::to_string(e.exit_code) + " without a result",
                  seconds);
    }
    const bool done = isDone(dir, p);
    result.failed += done ? 0 : 1;
    progress.pointEnded(p, done, seconds, running.size());
  }
  progress.finish();
  return result;
}

// The sweep.json of DIR; throws naming the option when there is none.
Json sweepIndex(const std::string& option, const std::string& dir) {
  Json index = readSweepFile(fs::path(dir) / "sweep.json");
  if (!index.is_object()) throw stimuli::InputError(option + " " + dir + ": no sweep.json there");
  return index;
}

int sweepStatus(const std::string& dir, const Json& index) {
  std::size_t done = 0, failed = 0, missing = 0;
  std::string failures;
  for (const Json& p : index["points"]) {
    const Json marker = readSweepFile(pointDir(dir, p["id"].get<std::string>()) / "point.json");
    if (!marker.is_object()) {
      ++missing;
    } else if (marker.value("status", "") == "done") {
      ++done;
    } else {
      ++failed;
      failures += "  point " + p["index"].dump() + " (" + pointLabel(index, p) +
                  "): " + marker.value("error", std::string()) + "\n";
    }
  }
  std::cout << dir << ": " << index["points"].size() << " points, " << done << " done, " << failed
            << " failed, " << missing << " not run\n"
            << failures;
  const Json job = readSweepFile(fs::path(dir) / "slurm" / "job.json");
  if (missing > 0 && job.is_object()) {
    std::cout << "  submitted as Slurm job " << job["job_id"].get<std::string>()
              << "; its points not run may still be queued or running\n";
  }
  return failed + missing == 0 ? kExitOk : kExitMismatch;
}

int collect(const std::string& dir) {
  const Json index = sweepIndex("--collect", dir);
  writeFileAtomically(dir + "/results.csv", formatSweepResults(dir, index));
  const int code = sweepStatus(dir, index);
  std::cout << "results in " << dir << "/results.csv\n";
  return code;
}

// The points to run as one Slurm job array; the tasks write their own markers.
int submit(const SweepCommandOptions& o, const std::string& dir, const Json& index,
           const std::vector<std::size_t>& todo) {
  if (todo.empty()) return collect(dir);
  SlurmArray array;
  array.executable = executablePath();
  array.spec = fs::absolute(o.spec).string();
  array.dir = fs::absolute(dir).string();
  array.name = "hsvsim-" + fs::path(o.spec).stem().string();
  array.max_running = o.jobs == 0 ? static_cast<unsigned>(todo.size()) : o.jobs;
  array.options = o.slurm_options;
  for (std::size_t k : todo) {
    const Json& p = index["points"][k];
    freshPointDir(dir, p);
    array.points.push_back({k, p["id"].get<std::string>()});
  }
  fs::remove(fs::path(dir) / "results.csv");
  const std::string job = submitSlurmArray(array);
  writeFileAtomically(dir + "/slurm/job.json",
                      Json{{"job_id", job}, {"points", todo}}.dump(2) + "\n");
  std::cout << dir << ": " << todo.size() << " point(s) submitted as Slurm job " << job
            << "; hsvsim sweep --status " << dir << " follows them, hsvsim sweep --collect " << dir
            << " writes results.csv\n";
  return kExitOk;
}

int drive(const SweepCommandOptions& o) {
  const SweepSpec spec = loadSweepSpec(o.spec);
  PointIdentifier identifier(executableHash());
  std::vector<PointIdentity> ids;
  ids.reserve(spec.points.size());
  for (const SweepPoint& p : spec.points) ids.push_back(identifier.identify(p));
  const std::string dir = outDirOf(o);
  const Json index = indexOf(spec, ids);
  makeDirectories(dir);
  writeFileAtomically(dir + "/sweep.json", index.dump(2) + "\n");
  std::vector<std::size_t> todo;
  for (const Json& p : index["points"]) {
    if (!(o.resume && isDone(dir, p))) todo.push_back(p["index"].get<std::size_t>());
  }
  if (todo.size() < spec.points.size()) {
    std::cerr << "hsvsim: sweep: " << spec.points.size() - todo.size()
              << " point(s) already done with the same inputs\n";
  }
  if (o.slurm) return submit(o, dir, index, todo);
  const PointsRun run = runPoints(o, dir, index, todo);
  writeFileAtomically(dir + "/results.csv", formatSweepResults(dir, index));
  if (run.signal) {
    std::cerr << "hsvsim: sweep stopped by signal " << run.signal
              << "; --resume runs what is not done\n";
    return 128 + run.signal;
  }
  std::cout << dir << ": " << spec.points.size() << " points, " << todo.size() << " run, "
            << run.failed << " failed; results in " << dir << "/results.csv\n";
  return run.failed == 0 ? kExitOk : kExitMismatch;
}

}  // namespace

int runSweepCommand(const SweepCommandOptions& o) {
  try {
    if (!o.status_dir.empty())
      return sweepStatus(o.status_dir, sweepIndex("--status", o.status_dir));
    if (!o.collect_dir.empty()) return collect(o.collect_dir);
    return o.has_point ? runPoint(o) : drive(o);
  } catch (const stimuli::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::runtime_error& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
}

}  // namespace hsvsim::testbench
