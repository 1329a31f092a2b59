// The hsvsim command line (docs/cli.md).

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <systemc>

#include "golden/algorithm.h"
#include "stimuli/gltf_model.h"
#include "stimuli/scene_description.h"
#include "stimuli/stream_writer.h"
#include "stimuli/walkthrough.h"
#include "testbench/config_command.h"
#include "testbench/golden_command.h"
#include "testbench/run_command.h"
#include "testbench/sweep_command.h"
#include "testbench/verify_command.h"
#include "tlm/fault.h"

namespace {

using hsvsim::testbench::kExitOk;
using hsvsim::testbench::kExitOutput;
using hsvsim::testbench::kExitUsage;

// Child processes run at once by sweep and verify (-j): far above any machine's cores, far
// below the process table's size.
constexpr unsigned kMaxJobs = 4096;

// Accepts bf, db, h, hdb or all, possibly repeated or comma-separated; each algorithm once,
// in the order first named.
bool parseAlgorithms(const std::vector<std::string>& keys,
                     std::vector<hsvsim::golden::Algorithm>& out) {
  out.clear();
  for (const std::string& k : keys) {
    if (k == "all") {
      for (const auto a : hsvsim::golden::kAllAlgorithms) {
        if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
      }
      continue;
    }
    const auto a = hsvsim::golden::parseAlgorithm(k);
    if (!a) {
      std::cerr << "hsvsim: --algorithm '" << k << "' is not one of bf, db, h, hdb, all\n";
      return false;
    }
    if (std::find(out.begin(), out.end(), *a) == out.end()) out.push_back(*a);
  }
  return true;
}

// `hsvsim stimuli`: a scene's frames (the default scene's without --scene) to a stream file.
int writeStimuli(const std::string& scene_arg, const std::string& frames, const std::string& out) {
  const std::string scene = scene_arg.empty() ? hsvsim::testbench::kDefaultScene : scene_arg;
  try {
    const hsvsim::stimuli::Walkthrough walk(hsvsim::stimuli::resolveScene(scene));
    for (const std::string& w : walk.warnings()) std::cerr << "hsvsim: warning: " << w << "\n";
    hsvsim::testbench::FrameRange range{0, walk.frameCount() - 1};
    if (!frames.empty()) {
      if (!hsvsim::testbench::parseFrameRange(frames, range)) return kExitUsage;
      if (range.last >= walk.frameCount()) {
        std::cerr << "hsvsim: --frames " << frames << ": scene " << scene << " has frames 0.."
                  << walk.frameCount() - 1 << "\n";
        return kExitUsage;
      }
    }
    // Only now, with every argument checked, is the output opened.
    hsvsim::stimuli::StreamWriter writer(out, hsvsim::stimuli::encodingForPath(out));
    // One line per frame on stdout: what the stream holds.
    for (std::uint32_t i = range.first; i <= range.last; ++i) {
      const hsvsim::golden::Frame f = walk.frame(i);
      std::size_t sv = 0, zfail = 0;
      for (const auto& v : f.volumes) {
        sv += v.triangles.size();
        zfail += v.method == hsvsim::golden::StencilMethod::ZFail ? 1 : 0;
      }
      std::cout << "frame " << i << ": " << f.occluders.size() << " occluder triangles, " << sv
                << " shadow-volume triangles in " << f.volumes.size() << " volumes (" << zfail
                << " Z-fail, " << f.volumes.size() - zfail << " Z-pass)\n";
      writer.write(f);
    }
    writer.commit();
  } catch (const hsvsim::stimuli::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
  return kExitOk;
}

// --scene, --stream and --frames together; false with a message otherwise.
// The options that choose a command's frames: a stream, or a scene with its frames,
// resolution and submission order.
class InputArguments {
 public:
  InputArguments(CLI::App& cmd, hsvsim::testbench::InputOptions& input) : input_(input) {
    cmd.add_option("--stream", input.stream, "Stream file (.hsvs or .hsvb)");
    cmd.add_option("--scene", input.scene, "Scene file or built-in scene name (default: knights)");
    frames_option_ = cmd.add_option("--frames", frames_, "Frames A..B of the scene");
    resolution_option_ = cmd.add_option(
        "--resolution", resolution_, "The scene at WxH pixels instead of its own (e.g. 2048x1536)");
    volume_order_option_ =
        cmd.add_option("--volume-order", volume_order_,
                       "The scene's volumes in this order: as_built, front_to_back, back_to_front, "
                       "largest_first or random");
    triangle_order_option_ = cmd.add_option(
        "--triangle-order", triangle_order_,
        "The triangles of each volume in this order: as_built, silhouette_loop or morton");
  }

  // Checks the options and fills the input; false with a message on stderr.
  bool apply() {
    if (!input_.scene.empty() && !input_.stream.empty()) {
      std::cerr << "hsvsim: --scene and --stream exclude each other\n";
      return false;
    }
    // An option given with an empty value is checked like any other value, and refused.
    for (const CLI::Option* option :
         {frames_option_, resolution_option_, volume_order_option_, triangle_order_option_}) {
      if (option->count() > 0 && !input_.stream.empty()) {
        std::cerr << "hsvsim: " << option->get_name() << " applies to scenes, not to --stream\n";
        return false;
      }
    }
    if (frames_option_->count() > 0) {
      if (!hsvsim::testbench::parseFrameRange(frames_, input_.frames)) return false;
      input_.has_frames = true;
    }
    if (resolution_option_->count() > 0 &&
        !hsvsim::testbench::parseResolution(resolution_, input_)) {
      return false;
    }
    if (volume_order_option_->count() > 0) {
      input_.volume_order = hsvsim::stimuli::parseVolumeOrder(volume_order_);
      if (!input_.volume_order) {
        std::cerr << "hsvsim: --volume-order " << volume_order_ << ": expected "
                  << hsvsim::stimuli::kVolumeOrderNames << "\n";
        return false;
      }
    }
    if (triangle_order_option_->count() > 0) {
      input_.triangle_order = hsvsim::stimuli::parseTriangleOrder(triangle_order_);
      if (!input_.triangle_order) {
        std::cerr << "hsvsim: --triangle-order " << triangle_order_ << ": expected "
                  << hsvsim::stimuli::kTriangleOrderNames << "\n";
        return false;
      }
    }
    return true;
  }

 private:
  hsvsim::testbench::InputOptions& input_;
  std::string frames_, resolution_, volume_order_, triangle_order_;
  CLI::Option* frames_option_;
  CLI::Option* resolution_option_;
  CLI::Option* volume_order_option_;
  CLI::Option* triangle_order_option_;
};

void addInjectOption(CLI::App& cmd, std::string& inject) {
  cmd.add_option("--inject", inject,
                 "Arm a deliberate model bug (docs/verification.md): " + hsvsim::mem::faultNames());
}

void addTraceOptions(CLI::App& cmd, hsvsim::testbench::RunCommandOptions& o) {
  cmd.add_option("--trace-tile", o.trace_tile,
                 "Trace every transaction and pair behind tile X,Y (CSV)");
  cmd.add_option("--trace-address", o.trace_address,
                 "Trace every transaction touching bytes A..B (decimal or 0x hex)");
  cmd.add_option("--trace-csv", o.trace_csv, "Where the trace goes (run: <out>/trace.csv)");
}

// Each subcommand: its options registered on the command line, then checked and run.
class GoldenSubcommand {
 public:
  explicit GoldenSubcommand(CLI::App& app)
      : cmd_(app.add_subcommand("golden", "Run a stream or a scene through the golden model")),
        input_(*cmd_, o_.input) {
    cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
    cmd_->add_option("--tile-size", o_.tile_size, "Tile size in pixels: 4, 8, 16 or 32");
    cmd_->add_option("--z-compression", o_.z_compression,
                     "Fraction of Z traffic saved by compression");
    cmd_->add_option("--depth-bounds-test", o_.depth_bounds_test,
                     "DB's depth-bounds test: tile or pixel (stage2.depth_bounds_test)");
    cmd_->add_option("--out", o_.out_dir, "Output directory");
    cmd_->add_flag("--no-images", no_images_, "Write no per-frame images");
  }
  bool chosen() const { return cmd_->parsed(); }
  int execute() {
    if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
    o_.images = !no_images_;
    if (!input_.apply()) return kExitUsage;
    return hsvsim::testbench::runGoldenCommand(o_);
  }

 private:
  CLI::App* cmd_;
  hsvsim::testbench::GoldenCommandOptions o_;
  InputArguments input_;
  std::vector<std::string> algorithms_{"all"};
  bool no_images_ = false;
};

class RunSubcommand {
 public:
  explicit RunSubcommand(CLI::App& app)
      : cmd_(app.add_subcommand(
            "run",
            "Run a scene or a stream through the TLM model, checked against the golden model")),
        input_(*cmd_, o_.input) {
    cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
    cmd_->add_option("--set", o_.settings, "Override a configuration key: key=value");
    cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
    cmd_->add_option("--out", o_.out_dir, "Output directory");
    cmd_->add_flag("--no-images", no_images_, "Write no images");
    cmd_->add_option("--images-frame", o_.images_frame,
                     "Frame whose images are written (default: the middle one)")
        ->each([this](const std::string&) { o_.has_images_frame = true; });
    cmd_->add_flag("--quiet", o_.quiet, "No progress on stderr");
    cmd_->add_option("--vcd", o_.vcd, "Write waveforms of the pipelines to this VCD file");
    cmd_->add_option("--vcd-window", o_.vcd_window,
                     "Bound the VCD to simulated times T0..T1 (e.g. 0..2ms)");
    cmd_->add_option("--vcd-frames", vcd_frames_, "Bound the VCD to frames A..B");
    cmd_->add_option("--vcd-sample", o_.vcd_sample,
                     "Sampling period of the VCD's values (default 10us)");
    addInjectOption(*cmd_, o_.inject);
    cmd_->add_option("--coverage", o_.coverage, "Write the functional coverage here (JSON)");
    addTraceOptions(*cmd_, o_);
  }
  bool chosen() const { return cmd_->parsed(); }
  // With no subcommand: the default scene through every algorithm, with the waves of its
  // first frame.
  void makeDefaultRun() {
    o_.vcd = "waves/hsvsim.vcd";
    o_.has_vcd_frames = true;
    o_.vcd_frames = {0, 0};
  }
  int execute() {
    if (!vcd_frames_.empty()) {
      if (!hsvsim::testbench::parseFrameRange(vcd_frames_, o_.vcd_frames)) return kExitUsage;
      o_.has_vcd_frames = true;
    }
    if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
    o_.images = !no_images_;
    if (!input_.apply()) return kExitUsage;
    return hsvsim::testbench::runTlmCommand(o_);
  }

 private:
  CLI::App* cmd_;
  hsvsim::testbench::RunCommandOptions o_;
  InputArguments input_;
  std::vector<std::string> algorithms_{"all"};
  std::string vcd_frames_;
  bool no_images_ = false;
};

class CheckSubcommand {
 public:
  explicit CheckSubcommand(CLI::App& app)
      : cmd_(app.add_subcommand("check",
                                "TLM model vs golden model; exit code 0 only when bit-exact")) {
    o_.check_only = true;
    cmd_->add_option("--stream", o_.input.stream, "Stream file (.hsvs or .hsvb)")->required();
    cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
    cmd_->add_option("--set", o_.settings, "Override a configuration key: key=value");
    cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
    addInjectOption(*cmd_, o_.inject);
    cmd_->add_option("--coverage", o_.coverage, "Write the functional coverage here (JSON)");
    addTraceOptions(*cmd_, o_);
  }
  bool chosen() const { return cmd_->parsed(); }
  int execute() {
    if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
    return hsvsim::testbench::runTlmCommand(o_);
  }

 private:
  CLI::App* cmd_;
  hsvsim::testbench::RunCommandOptions o_;
  std::vector<std::string> algorithms_{"all"};
};

class VerifySubcommand {
 public:
  explicit VerifySubcommand(CLI::App& app)
      : cmd_(app.add_subcommand(
            "verify", "Constrained-random seeds through the TLM model against the golden model")) {
    cmd_->add_option("--seeds", seeds_, "Seeds A..B (or one seed)");
    cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
    cmd_->add_option("--set", o_.settings,
                     "Override a configuration key: key=value (over the generator's settings)");
    cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
    cmd_->add_option("--weight", o_.weights, "Set a generator weight: name=value");
    cmd_->add_flag("--list-weights", o_.list_weights, "Print every weight of the generator");
    cmd_->add_option("-j,--jobs", o_.jobs, "Seeds run at once (default 1)")
        ->check(CLI::Range(1u, kMaxJobs));
    cmd_->add_option("--out", o_.out_dir, "Output directory (default out/verify)");
    cmd_->add_flag("--no-shrink", no_shrink_, "Do not shrink failing seeds");
    cmd_->add_option("--shrink-runs", o_.shrink_runs, "Runs each shrinking may take (default 400)");
    cmd_->add_option("--max-failures", o_.max_failures,
                     "Stop after this many failing seeds (default 10)");
    cmd_->add_option("--coverage", o_.coverage,
                     "Also write the merged functional coverage here (JSON)");
    cmd_->add_option("--coverage-baseline", o_.coverage_baseline,
                     "Fail when a bin this coverage file hit is left empty");
    addInjectOption(*cmd_, o_.inject);
  }
  bool chosen() const { return cmd_->parsed(); }
  int execute() {
    if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
    o_.shrink = !no_shrink_;
    if (!o_.list_weights) {
      if (seeds_.empty()) {
        std::cerr << "hsvsim: verify needs --seeds A..B\n";
        return kExitUsage;
      }
      const auto seeds = hsvsim::testbench::readFrameRange(seeds_);
      if (!seeds) {
        std::cerr << "hsvsim: --seeds " << seeds_ << ": expected A..B or A (A <= B, decimal)\n";
        return kExitUsage;
      }
      o_.seeds = *seeds;
    }
    return hsvsim::testbench::runVerifyCommand(o_);
  }

 private:
  CLI::App* cmd_;
  hsvsim::testbench::VerifyCommandOptions o_;
  std::vector<std::string> algorithms_{"all"};
  std::string seeds_;
  bool no_shrink_ = false;
};

class ConfigSubcommand {
 public:
  explicit ConfigSubcommand(CLI::App& app)
      : cmd_(app.add_subcommand(
            "config",
            "Print the resolved configuration (--dump) or the parameter table (--list)")) {
    cmd_->add_flag("--dump", o_.dump, "The complete resolved configuration as JSON");
    cmd_->add_flag("--list", o_.list,
                   "Every parameter: key, default, unit, allowed values, description");
    cmd_->add_flag("--markdown", o_.markdown, "With --list: as a Markdown table");
    cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
    cmd_->add_option("--set", o_.settings, "Override a configuration key: key=value");
  }
  bool chosen() const { return cmd_->parsed(); }
  int execute() { return hsvsim::testbench::runConfigCommand(o_); }

 private:
  CLI::App* cmd_;
  hsvsim::testbench::ConfigCommandOptions o_;
};

class StimuliSubcommand {
 public:
  explicit StimuliSubcommand(CLI::App& app)
      : cmd_(app.add_subcommand("stimuli", "Write a scene's frames as a stream file")) {
    cmd_->add_option("-o,--output", out_, "Output stream (.hsvs text, .hsvb binary)")->required();
    cmd_->add_option("--scene", scene_, "Scene file or built-in scene name (default: knights)");
    cmd_->add_option("--frames", frames_, "Frames A..B of the scene");
  }
  bool chosen() const { return cmd_->parsed(); }
  int execute() { return writeStimuli(scene_, frames_, out_); }

 private:
  CLI::App* cmd_;
  std::string out_, scene_, frames_;
};

class SweepSubcommand {
 public:
  explicit SweepSubcommand(CLI::App& app)
      : cmd_(app.add_subcommand("sweep",
                                "Run every point of a sweep specification through the TLM model")) {
    cmd_->add_option("spec", o_.spec, "Sweep specification (JSON, docs/exploration.md)");
    cmd_->add_option("-j,--jobs", o_.jobs,
                     "Points run at once (default 1; on Slurm the array's %M, default no limit)")
        ->check(CLI::Range(1u, kMaxJobs));
    cmd_->add_option("--out", o_.out_dir, "Sweep directory (default out/<spec's name>)");
    cmd_->add_flag("--resume", o_.resume, "Skip points already done with the same inputs");
    cmd_->add_option("--launcher", launcher_, "Where points run: local (default) or slurm")
        ->check(CLI::IsMember({"local", "slurm"}));
    cmd_->add_option("--partition", o_.slurm_options.partition, "Slurm partition");
    cmd_->add_option("--time", o_.slurm_options.time_limit, "Slurm time limit per point");
    cmd_->add_option("--mem", o_.slurm_options.memory, "Slurm memory per point (\"2G\")");
    cmd_->add_option("--account", o_.slurm_options.account, "Slurm account");
    cmd_->add_option("--point", o_.point, "Run point K of the spec in this process")
        ->each([this](const std::string&) { o_.has_point = true; });
    cmd_->add_option("--status", o_.status_dir, "Report the state of the sweep in DIR");
    cmd_->add_option("--collect", o_.collect_dir,
                     "Write DIR/results.csv from its points (after a Slurm sweep)");
  }
  bool chosen() const { return cmd_->parsed(); }
  int execute() {
    o_.slurm = launcher_ == "slurm";
    const int modes = !o_.spec.empty() + !o_.status_dir.empty() + !o_.collect_dir.empty();
    if (modes != 1) {
      std::cerr << "hsvsim: sweep needs a specification, or --status DIR or --collect DIR alone\n";
      return kExitUsage;
    }
    const bool slurm_options =
        !o_.slurm_options.partition.empty() || !o_.slurm_options.time_limit.empty() ||
        !o_.slurm_options.memory.empty() || !o_.slurm_options.account.empty();
    if (slurm_options && !o_.slurm) {
      std::cerr << "hsvsim: --partition, --time, --mem and --account need --launcher slurm\n";
      return kExitUsage;
    }
    return hsvsim::testbench::runSweepCommand(o_);
  }

 private:
  CLI::App* cmd_;
  hsvsim::testbench::SweepCommandOptions o_;
  std::string launcher_ = "local";
};

int runCommandLine(int argc, char** argv) {
  CLI::App app{"hsvsim: hierarchical shadow volume hardware model (Aila & Akenine-Moller 2004)"};
  app.require_subcommand(0, 1);
  GoldenSubcommand golden(app);
  RunSubcommand run(app);
  CheckSubcommand check(app);
  ConfigSubcommand config(app);
  StimuliSubcommand stimuli(app);
  SweepSubcommand sweep(app);
  VerifySubcommand verify(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (stimuli.chosen()) return stimuli.execute();
  if (sweep.chosen()) return sweep.execute();
  if (verify.chosen()) return verify.execute();
  if (config.chosen()) return config.execute();
  if (golden.chosen()) return golden.execute();
  if (check.chosen()) return check.execute();
  if (!run.chosen()) run.makeDefaultRun();
  return run.execute();
}

}  // namespace

// stdout carries the report: SystemC must not print its banner there. Set before
// SystemC's main() runs.
const bool kSystemCQuiet = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

// SystemC's own main() calls sc_main.
int sc_main(int argc, char** argv) {
  // Every expected failure is reported where it happens; this catches the unexpected.
  try {
    return runCommandLine(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: internal error: " << e.what() << "\n";
    return kExitOutput;
  }
}
