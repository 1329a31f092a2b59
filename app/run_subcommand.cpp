#include "app/run_subcommand.h"

#include <iostream>

#include "report/exit_code.h"
#include "sweep/bottleneck_study.h"

namespace hsvsim::app {

using report::kExitUsage;

RunSubcommand::RunSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand(
          "run",
          "Run a scene or a stream through the TLM model, checked against the golden model")),
      input_(*cmd_, o_.input) {
  cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
  cmd_->add_option("--set", o_.settings, "Override a configuration key: key=value");
  cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
  cmd_->add_option("--out", o_.out_dir, "Output directory");
  cmd_->add_flag(
      "--force", o_.force,
      "Replace the results of another command in --out (docs/cli.md, \"Output directories\")");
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
  cmd_->add_option("--rtl-coverage", o_.rtl_coverage,
                   "Run the RTL blocks with Verilator's line and toggle coverage and write it "
                   "here (verilator_coverage reads it)");
  addTraceOptions(*cmd_, o_);
  cmd_->add_flag("--bottleneck", bottleneck_,
                 "Rerun the frames with each resource twice as good in turn and name the one "
                 "that speeds them up most (docs/exploration.md)");
  jobs_option_ = cmd_->add_option("-j,--jobs", jobs_, "--bottleneck's reruns at once (default 1)")
                     ->check(CLI::Range(1u, kMaxJobs));
}

void RunSubcommand::makeDefaultRun() {
  o_.vcd = "waves/hsvsim.vcd";
  o_.has_vcd_frames = true;
  o_.vcd_frames = {0, 0};
}

int RunSubcommand::execute() {
  if (!vcd_frames_.empty()) {
    if (!testbench::parseFrameRange(vcd_frames_, o_.vcd_frames)) return kExitUsage;
    o_.has_vcd_frames = true;
  }
  if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
  o_.images = !no_images_;
  if (!input_.apply()) return kExitUsage;
  if (jobs_option_->count() > 0 && !bottleneck_) {
    std::cerr << "hsvsim: -j applies to --bottleneck's reruns\n";
    return kExitUsage;
  }
  if (bottleneck_) {
    if (!o_.inject.empty()) {
      std::cerr << "hsvsim: --bottleneck measures the design as configured, not with --inject's "
                   "fault\n";
      return kExitUsage;
    }
    o_.bottleneck = sweep::bottleneckStudyRunner({o_.input, o_.algorithms, jobs_, o_.quiet});
  }
  return report::runTlmSession(o_);
}

}  // namespace hsvsim::app
