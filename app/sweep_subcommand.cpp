#include "app/sweep_subcommand.h"

#include <iostream>

#include "report/exit_code.h"

namespace hsvsim::app {

using report::kExitUsage;

SweepSubcommand::SweepSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand("sweep",
                              "Run every point of a sweep specification through the TLM model")) {
  cmd_->add_option("spec", o_.spec, "Sweep specification (JSON, docs/exploration.md)");
  cmd_->add_option("-j,--jobs", o_.jobs,
                   "Points run at once (default 1; on Slurm the array's %M, default no limit)")
      ->check(CLI::Range(1u, kMaxJobs));
  cmd_->add_option("--out", o_.out_dir, "Sweep directory (default out/<spec's name>)");
  cmd_->add_flag(
      "--force", o_.force,
      "Replace the results of another command in --out (docs/cli.md, \"Output directories\")");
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

int SweepSubcommand::execute() {
  o_.slurm = launcher_ == "slurm";
  const int modes = !o_.spec.empty() + !o_.status_dir.empty() + !o_.collect_dir.empty();
  if (modes != 1) {
    std::cerr << "hsvsim: sweep needs a specification, or --status DIR or --collect DIR alone\n";
    return kExitUsage;
  }
  const bool slurm_options = !o_.slurm_options.partition.empty() ||
                             !o_.slurm_options.time_limit.empty() ||
                             !o_.slurm_options.memory.empty() || !o_.slurm_options.account.empty();
  if (slurm_options && !o_.slurm) {
    std::cerr << "hsvsim: --partition, --time, --mem and --account need --launcher slurm\n";
    return kExitUsage;
  }
  return sweep::runSweep(o_);
}

}  // namespace hsvsim::app
