#include "verify/regression.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/input_error.h"
#include "config/named_configuration.h"
#include "config/pipeline_config.h"
#include "config/run_configuration.h"
#include "modules/fault_catalog.h"
#include "modules/rtl_mutations.h"
#include "report/coverage_report.h"
#include "report/exit_code.h"
#include "report/output_directory.h"
#include "report/rtl_code_coverage.h"
#include "report/run_status.h"
#include "stimuli/output_file.h"
#include "stimuli/stream_writer.h"
#include "sweep/child_process.h"
#include "testbench/progress_line.h"
#include "verify/coverage_closure.h"
#include "verify/frame_shrinker.h"
#include "verify/verify_case.h"

namespace hsvsim::verify {

using report::CoverageData;
using report::RunStatus;
using sweep::ChildExit;
using sweep::commandLine;
using sweep::executablePath;
using sweep::JobPool;
using sweep::runChild;
using sweep::startChild;
using sweep::TerminationSignals;

using report::kExitMismatch;
using report::kExitModel;
using report::kExitOk;
using report::kExitOutput;
using report::kExitUsage;

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// A failure of the command itself, with its exit code.
struct VerifyError {
  int exit_code;
  std::string message;
};

// What a failing seed did, from its `check` log.
struct SeedFailure {
  std::uint32_t seed = 0;
  int exit_code = 0;
  std::vector<golden::Algorithm> algorithms;  // those that differ (all, when the model stopped)
  std::string message;                        // the first error line of the log
};

std::string failureKind(int exit_code) {
  if (exit_code == kExitMismatch) return "mismatch";
  if (exit_code == kExitModel) return "model stopped";
  return "error (exit " + std::to_string(exit_code) + ")";
}

SeedFailure readFailure(std::uint32_t seed, int exit_code, const fs::path& log,
                        const std::vector<golden::Algorithm>& ran) {
  SeedFailure f{seed, exit_code, {}, ""};
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    for (golden::Algorithm a : ran) {
      if (line.rfind(std::string(golden::algorithmLabel(a)) + ": MISMATCH", 0) == 0)
        f.algorithms.push_back(a);
    }
    if (f.message.empty() && line.rfind("hsvsim: ", 0) == 0 &&
        line.rfind("hsvsim: warning", 0) != 0) {
      f.message = line.substr(8);
    }
  }
  // A model that stopped names the pipeline it stopped in ("Error: h.stage2...").
  for (golden::Algorithm a : ran) {
    if (f.algorithms.empty() &&
        f.message.find("Error: " + std::string(golden::algorithmKey(a)) + ".") != std::string::npos)
      f.algorithms.push_back(a);
  }
  if (f.algorithms.empty()) f.algorithms = ran;
  return f;
}

VerifyError stoppedBy(int signal) {
  return VerifyError{128 + signal, "verify stopped by signal " + std::to_string(signal)};
}

class Verification {
 public:
  Verification(const VerifyOptions& o, const VerifyWeights& weights)
      : o_(o), weights_(weights), exe_(executablePath()), dir_(fs::absolute(o.out_dir)) {
    if (!o.config_file.empty()) {
      config_ = fs::absolute(config::configurationFilePath(o.config_file)).string();
    }
  }

  // The command that repeats one seed of this regression, as a new shell in any directory
  // runs it: this executable and every file by its absolute path.
  std::string reproduce(std::uint32_t seed) const {
    std::vector<std::string> args{exe_, "verify", "--seeds", std::to_string(seed)};
    if (!config_.empty()) args.insert(args.end(), {"--config", config_});
    for (const std::string& s : o_.settings) args.insert(args.end(), {"--set", s});
    if (o_.algorithms.size() != golden::kAllAlgorithms.size())
      args.insert(args.end(), {"--algorithm", golden::algorithmKeyList(o_.algorithms)});
    for (const std::string& w : o_.weights) args.insert(args.end(), {"--weight", w});
    if (!o_.inject.empty()) args.insert(args.end(), {"--inject", o_.inject});
    return commandLine(args);
  }

  // `hsvsim check` of a stream under the generator's settings and then the user's.
  std::vector<std::string> checkArgs(const std::string& exe, const fs::path& stream,
                                     const std::vector<std::string>& settings,
                                     const std::vector<golden::Algorithm>& algorithms) const {
    std::vector<std::string> args{exe, "check", "--stream", stream.string()};
    if (!config_.empty()) args.insert(args.end(), {"--config", config_});
    for (const std::string& s : settings) args.insert(args.end(), {"--set", s});
    for (const std::string& s : o_.settings) args.insert(args.end(), {"--set", s});
    args.insert(args.end(), {"--algorithm", golden::algorithmKeyList(algorithms)});
    if (!o_.inject.empty()) args.insert(args.end(), {"--inject", o_.inject});
    return args;
  }

  // Every seed, `jobs` at once; the failing ones, in seed order. Returns early once
  // max_failures seeds failed, or a termination signal came (`signals` then says which).
  std::vector<SeedFailure> regress(TerminationSignals& signals) {
    stimuli::makeDirectories((dir_ / "running").string());
    std::map<std::uint32_t, SeedFailure> failures;
    const std::uint64_t first = o_.seeds.first;
    JobPool pool(signals, o_.jobs == 0 ? 1 : o_.jobs);
    auto seedOf = [&](std::size_t job) { return static_cast<std::uint32_t>(first + job); };
    auto ended = [&](std::size_t job, const ChildExit& exit) {
      const std::uint32_t seed = seedOf(job);
      ++run_;
      if (signals.received()) return;
      collectCoverage(seed);
      if (exit.exit_code == kExitOk) {
        fs::remove(streamPath(seed));
        fs::remove(logPath(seed));
      } else {
        failures.emplace(seed, recordFailure(seed, exit));
      }
      progress(failures.size(), o_.seeds.last - first + 1);
    };
    pool.run(
        o_.seeds.last - first + 1, [&](std::size_t job) { return start(seedOf(job)); }, ended,
        [&] { return failures.size() < o_.max_failures; });
    progress_.breakLine();
    fs::remove_all(dir_ / "running");
    std::vector<SeedFailure> out;
    out.reserve(failures.size());
    for (auto& [seed, f] : failures) out.push_back(std::move(f));
    return out;
  }

  // The smallest stream, and fewest settings, that still fail as the seed did; written
  // with the scoreboard's report beside the seed's own stream.
  Json shrink(const SeedFailure& f, TerminationSignals& signals) {
    const fs::path dir = failureDir(f.seed);
    const VerifyCase c = caseOf(f.seed);
    const std::vector<golden::Algorithm> one{f.algorithms.front()};
    ShrinkBudget budget(o_.shrink_runs);
    auto fails = [&](const golden::Frame& frame, const std::vector<std::string>& settings) {
      if (const int signal = signals.received()) throw stoppedBy(signal);
      stimuli::writeStream((dir / "candidate.hsvs").string(), {frame});
      const ChildExit e = runChild(checkArgs(exe_, dir / "candidate.hsvs", settings, one),
                                   (dir / "candidate.log").string());
      return e.exit_code == f.exit_code;
    };
    const std::vector<std::string> settings = shrinkSettings(
        c.settings, [&](const std::vector<std::string>& s) { return fails(c.frame, s); }, budget);
    const golden::Frame frame = shrinkFrame(
        c.frame, [&](const golden::Frame& candidate) { return fails(candidate, settings); },
        budget);
    fs::remove(dir / "candidate.hsvs");
    fs::remove(dir / "candidate.log");
    stimuli::writeStream((dir / "shrunk.hsvs").string(), {frame});
    const std::vector<std::string> args = checkArgs(exe_, dir / "shrunk.hsvs", settings, one);
    const ChildExit e = runChild(args, (dir / "shrunk.txt").string());
    stimuli::writeFileAtomically((dir / "shrunk_command.txt").string(), commandLine(args) + "\n");
    std::size_t triangles = 0;
    for (const auto& v : frame.volumes) triangles += v.triangles.size();
    return {{"stream", (dir / "shrunk.hsvs").string()},
            {"report", (dir / "shrunk.txt").string()},
            {"command", commandLine(args)},
            {"still_fails", e.exit_code == f.exit_code},
            {"settings", settings},
            {"volumes", frame.volumes.size()},
            {"triangles", triangles},
            {"occluders", frame.occluders.size()},
            {"width", frame.width},
            {"height", frame.height},
            {"runs", budget.used()},
            {"budget_spent", budget.spent()}};
  }

  fs::path failureDir(std::uint32_t seed) const {
    return dir_ / "failures" / ("seed_" + std::to_string(seed));
  }
  const CoverageData& coverage() const { return coverage_; }
  const report::CodeCoverage& rtlCoverage() const { return rtl_coverage_; }
  std::size_t seedsRun() const { return run_; }

 private:
  VerifyCase caseOf(std::uint32_t seed) const {
    return makeVerifyCase(seed, weights_,
                          [this](std::vector<std::string> drawn) { return fit(std::move(drawn)); });
  }

  // The configuration of the generator's settings under the user's; nullopt when it breaks
  // a rule.
  std::optional<config::PipelineConfig> resolve(const std::vector<std::string>& drawn) const {
    std::vector<std::string> all = drawn;
    all.insert(all.end(), o_.settings.begin(), o_.settings.end());
    try {
      return config::loadConfiguration(o_.config_file, all);
    } catch (const config::ConfigError&) {
      return std::nullopt;
    }
  }

  // The generator's settings that run with the user's: those of keys the user sets go (the
  // user's win), then, while the whole breaks a rule between keys, the latest one whose
  // removal alone mends it, else the latest.
  FittedSettings fit(std::vector<std::string> drawn) const {
    std::vector<std::string> kept;
    for (std::string& s : drawn) {
      const std::string key = s.substr(0, s.find('='));
      const bool pinned =
          std::any_of(o_.settings.begin(), o_.settings.end(),
                      [&](const std::string& u) { return u.rfind(key + "=", 0) == 0; });
      if (!pinned) kept.push_back(std::move(s));
    }
    std::optional<config::PipelineConfig> config = resolve(kept);
    while (!config && !kept.empty()) {
      std::size_t drop = kept.size() - 1;
      for (std::size_t i = kept.size(); i-- > 0;) {
        std::vector<std::string> without = kept;
        without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
        if (resolve(without)) {
          drop = i;
          break;
        }
      }
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(drop));
      config = resolve(kept);
    }
    if (!config) config = resolve({});
    return {kept, config->frame.tile_size, config->stage1.shared_sample};
  }

  fs::path streamPath(std::uint32_t seed) const {
    return dir_ / "running" / ("seed_" + std::to_string(seed) + ".hsvs");
  }
  fs::path logPath(std::uint32_t seed) const {
    return dir_ / "running" / ("seed_" + std::to_string(seed) + ".log");
  }

  fs::path coveragePath(std::uint32_t seed) const {
    return dir_ / "running" / ("seed_" + std::to_string(seed) + ".coverage.json");
  }
  fs::path rtlCoveragePath(std::uint32_t seed) const {
    return dir_ / "running" / ("seed_" + std::to_string(seed) + ".rtl_coverage.dat");
  }

  pid_t start(std::uint32_t seed) {
    const VerifyCase c = caseOf(seed);
    stimuli::writeStream(streamPath(seed).string(), {c.frame});
    std::vector<std::string> args = checkArgs(exe_, streamPath(seed), c.settings, o_.algorithms);
    args.insert(args.end(), {"--coverage", coveragePath(seed).string()});
    if (!o_.rtl_coverage.empty()) {
      args.insert(args.end(), {"--rtl-coverage", rtlCoveragePath(seed).string()});
    }
    return startChild(args, logPath(seed).string());
  }

  // The seed's coverage into the regression's; a seed that died wrote none.
  void collectCoverage(std::uint32_t seed) {
    std::error_code error;
    if (const fs::path path = coveragePath(seed); fs::exists(path, error)) {
      mergeCoverage(coverage_, report::readCoverage(path.string()));
      fs::remove(path);
    }
    if (const fs::path path = rtlCoveragePath(seed); fs::exists(path, error)) {
      report::mergeCodeCoverage(rtl_coverage_, report::readCodeCoverage(path.string()));
      fs::remove(path);
    }
  }

  SeedFailure recordFailure(std::uint32_t seed, const ChildExit& exit) {
    const fs::path dir = failureDir(seed);
    fs::remove_all(dir);
    stimuli::makeDirectories(dir.string());
    fs::rename(streamPath(seed), dir / "stream.hsvs");
    fs::rename(logPath(seed), dir / "report.txt");
    SeedFailure f = readFailure(seed, exit.signal ? -exit.signal : exit.exit_code,
                                dir / "report.txt", o_.algorithms);
    if (exit.signal) f.message = "killed by signal " + std::to_string(exit.signal);
    const VerifyCase c = caseOf(seed);
    stimuli::writeFileAtomically(
        (dir / "reproduce.txt").string(),
        reproduce(seed) + "\n" +
            commandLine(checkArgs(exe_, dir / "stream.hsvs", c.settings, o_.algorithms)) + "\n");
    progress_.breakLine();
    std::cout << "seed " << seed << ": " << failureKind(f.exit_code) << " ("
              << golden::algorithmKeyList(f.algorithms) << "): " << f.message
              << "\n  reproduce: " << reproduce(seed) << "\n";
    std::cout.flush();
    return f;
  }

  void progress(std::size_t failed, std::uint64_t total) {
    progress_.update("verify " + std::to_string(run_) + " of " + std::to_string(total) +
                         " seeds, " + std::to_string(failed) + " failed",
                     static_cast<double>(run_) / static_cast<double>(total));
  }

  const VerifyOptions& o_;
  VerifyWeights weights_;
  std::string exe_, config_;
  fs::path dir_;
  std::size_t run_ = 0;
  CoverageData coverage_;              // merged over the seeds run
  report::CodeCoverage rtl_coverage_;  // likewise, with --rtl-coverage
  testbench::ProgressLine progress_;
};

VerifyWeights weightsOf(const VerifyOptions& o) {
  VerifyWeights w;
  try {
    for (const std::string& a : o.weights) setWeight(w, a);
    checkWeights(w);
  } catch (const std::invalid_argument& e) {
    throw VerifyError{kExitUsage, e.what()};
  }
  return w;
}

// Every option checked, and the user's configuration read, before the output directory is
// made.
void checkOptions(const VerifyOptions& o) {
  bool rtl = false;
  try {
    rtl = config::loadConfiguration(o.config_file, o.settings).rtl.any();
  } catch (const std::exception& e) {
    throw VerifyError{kExitUsage, e.what()};
  }
  if (!o.rtl_coverage.empty() && !rtl) {
    throw VerifyError{kExitUsage, "--rtl-coverage " + o.rtl_coverage +
                                      ": no RTL block runs (set rtl.all=true, or an rtl.* block)"};
  }
  if (!o.rtl_coverage.empty() && modules::armedMutation(modules::faultNamed(o.inject))) {
    throw VerifyError{kExitUsage, "--rtl-coverage " + o.rtl_coverage + ": --inject " + o.inject +
                                      " runs a mutated block, which has no coverage build"};
  }
  if (o.algorithms.empty()) throw VerifyError{kExitUsage, "--algorithm: none given"};
  if (!o.inject.empty() && !modules::faultNamed(o.inject)) {
    throw VerifyError{kExitUsage,
                      "--inject " + o.inject + ": expected one of " + modules::faultNames()};
  }
  if (o.max_failures == 0) throw VerifyError{kExitUsage, "--max-failures: must be at least 1"};
}

// With --rtl-coverage: the seeds' code coverage merged into its file, and per block into
// <out>/rtl_coverage.txt; the summary line to print (empty without the option).
std::string writeRtlCoverage(const VerifyOptions& o, const report::CodeCoverage& merged) {
  if (o.rtl_coverage.empty()) return {};
  const std::vector<report::BlockCodeCoverage> blocks = report::summarizeCodeCoverage(merged);
  stimuli::writeFileAtomically(o.rtl_coverage, report::formatCodeCoverage(merged));
  stimuli::writeFileAtomically(o.out_dir + "/rtl_coverage.txt",
                               report::formatCodeCoverageTable(blocks));
  return report::codeCoverageSummaryLine(blocks) + " (" + o.out_dir + "/rtl_coverage.txt)\n";
}

int verify(const VerifyOptions& o, std::optional<RunStatus>& status) {
  const VerifyWeights weights = weightsOf(o);
  checkOptions(o);
  CoverageData baseline;
  if (!o.coverage_baseline.empty()) {
    try {
      baseline = report::readCoverage(o.coverage_baseline);
    } catch (const config::InputError& e) {
      throw VerifyError{kExitUsage, e.what()};
    }
  }
  try {
    report::takeOutputDirectory(o.out_dir, "verify", o.force);
  } catch (const config::InputError& e) {
    throw VerifyError{kExitUsage, e.what()};
  } catch (const std::runtime_error& e) {
    throw VerifyError{kExitOutput, e.what()};
  }
  try {
    stimuli::makeDirectories(o.out_dir);
    status.emplace(o.out_dir, "verify");
    fs::remove_all(fs::path(o.out_dir) / "failures");
  } catch (const std::exception& e) {
    throw VerifyError{kExitOutput, e.what()};
  }
  const auto start = Clock::now();
  Verification v(o, weights);
  TerminationSignals signals;
  const std::vector<SeedFailure> failures = v.regress(signals);
  if (const int signal = signals.received()) throw stoppedBy(signal);
  Json failed = Json::array();
  for (const SeedFailure& f : failures) {
    Json entry{{"seed", f.seed},
               {"kind", failureKind(f.exit_code)},
               {"algorithms", golden::algorithmKeyList(f.algorithms)},
               {"message", f.message},
               {"reproduce", v.reproduce(f.seed)},
               {"stream", (v.failureDir(f.seed) / "stream.hsvs").string()}};
    const bool shrinkable = f.exit_code == kExitMismatch || f.exit_code == kExitModel;
    if (o.shrink && shrinkable) {
      entry["shrunk"] = v.shrink(f, signals);
      const Json& s = entry["shrunk"];
      std::cout << "seed " << f.seed << " shrunk to " << s["volumes"] << " volume(s) of "
                << s["triangles"] << " triangle(s) and " << s["occluders"] << " occluder(s) at "
                << s["width"] << "x" << s["height"] << " in " << s["runs"]
                << " runs: " << s["stream"].get<std::string>() << "\n  "
                << s["command"].get<std::string>() << "\n";
    }
    failed.push_back(entry);
  }
  const CoverageData& coverage = v.coverage();
  const std::string coverage_json = report::coverageJson(coverage).dump(1) + "\n";
  stimuli::writeFileAtomically(o.out_dir + "/coverage.json", coverage_json);
  stimuli::writeFileAtomically(o.out_dir + "/coverage.txt", formatCoverageTable(coverage));
  if (!o.coverage.empty()) stimuli::writeFileAtomically(o.coverage, coverage_json);
  const std::string rtl_coverage_line = writeRtlCoverage(o, v.rtlCoverage());
  const std::vector<std::string> lost =
      baseline.empty() ? std::vector<std::string>{} : binsLost(baseline, coverage);
  const report::CoverageSummary covered = report::summarize(coverage);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const std::size_t total = o.seeds.last - o.seeds.first + 1;
  const Json summary{{"seeds", {o.seeds.first, o.seeds.last}},
                     {"run", v.seedsRun()},
                     {"passed", v.seedsRun() - failures.size()},
                     {"failed", failed},
                     {"stopped_early", v.seedsRun() < total},
                     {"coverage",
                      {{"bins", covered.bins},
                       {"bins_hit", covered.hit},
                       {"illegal_bins_hit", covered.illegal},
                       {"bins_lost", lost}}},
                     {"seconds", seconds}};
  stimuli::writeFileAtomically(o.out_dir + "/summary.json", summary.dump(2) + "\n");
  std::cout << "verify: seeds " << o.seeds.first << ".." << o.seeds.last << ": " << v.seedsRun()
            << " run, " << v.seedsRun() - failures.size() << " passed, " << failures.size()
            << " failed";
  if (v.seedsRun() < total) std::cout << " (stopped at --max-failures " << o.max_failures << ")";
  std::ostringstream time;
  time.precision(1);
  time << std::fixed << seconds;
  std::cout << "; " << time.str() << " s\n"
            << report::coverageSummaryLine(coverage) << " (" << o.out_dir << "/coverage.txt)\n"
            << rtl_coverage_line;
  for (const std::string& bin : lost) {
    std::cout << "coverage: " << bin << " was hit in " << o.coverage_baseline
              << " and is not now\n";
  }
  std::cout.flush();
  const bool passed = failures.empty() && lost.empty() && covered.illegal.empty();
  if (const int signal = signals.received()) throw stoppedBy(signal);
  return status->complete(passed ? kExitOk : kExitMismatch);
}

}  // namespace

int runVerify(const VerifyOptions& o) {
  std::optional<RunStatus> status;
  try {
    if (o.list_faults) {
      std::cout << modules::formatFaultTable();
      return kExitOk;
    }
    if (o.list_mutations) {
      std::cout << modules::formatMutationTable();
      return kExitOk;
    }
    if (o.list_weights) {
      std::cout << formatWeights(weightsOf(o));
      return kExitOk;
    }
    return verify(o, status);
  } catch (const VerifyError& e) {
    if (status) return status->fail(e.exit_code, e.message);
    std::cerr << "hsvsim: " << e.message << "\n";
    return e.exit_code;
  } catch (const std::exception& e) {
    if (status) return status->fail(kExitOutput, e.what());
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
}

}  // namespace hsvsim::verify
