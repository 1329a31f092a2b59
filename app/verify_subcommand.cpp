#include "app/verify_subcommand.h"

#include <iostream>

#include "report/exit_code.h"

namespace hsvsim::app {

using report::kExitUsage;

VerifySubcommand::VerifySubcommand(CLI::App& app)
    : cmd_(app.add_subcommand(
          "verify", "Constrained-random seeds through the TLM model against the golden model")) {
  cmd_->add_option("--seeds", seeds_, "Seeds A..B (or one seed)");
  cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
  cmd_->add_option("--set", o_.settings,
                   "Override a configuration key: key=value (over the generator's settings)");
  cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
  cmd_->add_option("--weight", o_.weights, "Set a generator weight: name=value");
  cmd_->add_flag("--list-weights", o_.list_weights, "Print every weight of the generator");
  cmd_->add_flag("--list-faults", o_.list_faults,
                 "Print every fault --inject arms: name, how often it fires, what it breaks");
  cmd_->add_flag("--list-mutations", o_.list_mutations,
                 "Print every RTL mutation --inject arms: name, what it breaks");
  cmd_->add_option("-j,--jobs", o_.jobs, "Seeds run at once (default 1)")
      ->check(CLI::Range(1u, kMaxJobs));
  cmd_->add_option("--out", o_.out_dir, "Output directory (default out/verify)");
  cmd_->add_flag(
      "--force", o_.force,
      "Replace the results of another command in --out (docs/cli.md, \"Output directories\")");
  cmd_->add_flag("--no-shrink", no_shrink_, "Do not shrink failing seeds");
  cmd_->add_option("--shrink-runs", o_.shrink_runs, "Runs each shrinking may take (default 400)");
  cmd_->add_option("--max-failures", o_.max_failures,
                   "Stop after this many failing seeds (default 10)");
  cmd_->add_option("--coverage", o_.coverage,
                   "Also write the merged functional coverage here (JSON)");
  cmd_->add_option("--coverage-baseline", o_.coverage_baseline,
                   "Fail when a bin this coverage file hit is left empty");
  cmd_->add_option("--rtl-coverage", o_.rtl_coverage,
                   "Run the RTL blocks with Verilator's line and toggle coverage and write it, "
                   "merged over the seeds, here (verilator_coverage reads it)");
  addInjectOption(*cmd_, o_.inject);
}

int VerifySubcommand::execute() {
  if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
  o_.shrink = !no_shrink_;
  if (!o_.list_weights && !o_.list_faults && !o_.list_mutations) {
    if (seeds_.empty()) {
      std::cerr << "hsvsim: verify needs --seeds A..B\n";
      return kExitUsage;
    }
    const auto seeds = testbench::readFrameRange(seeds_);
    if (!seeds) {
      std::cerr << "hsvsim: --seeds " << seeds_ << ": expected A..B or A (A <= B, decimal)\n";
      return kExitUsage;
    }
    o_.seeds = *seeds;
  }
  return verify::runVerify(o_);
}

}  // namespace hsvsim::app
