#include "app/check_subcommand.h"

#include "report/exit_code.h"

namespace hsvsim::app {

using report::kExitUsage;

CheckSubcommand::CheckSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand("check",
                              "TLM model vs golden model; exit code 0 only when bit-exact")) {
  o_.check_only = true;
  cmd_->add_option("--stream", o_.input.stream, "Stream file (.hsvs or .hsvb)")->required();
  cmd_->add_option("--config", o_.config_file, "Configuration file (JSON)");
  cmd_->add_option("--set", o_.settings, "Override a configuration key: key=value");
  cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
  addInjectOption(*cmd_, o_.inject);
  cmd_->add_option("--coverage", o_.coverage, "Write the functional coverage here (JSON)");
  cmd_->add_option("--rtl-coverage", o_.rtl_coverage,
                   "Run the RTL blocks with Verilator's line and toggle coverage and write it "
                   "here (verilator_coverage reads it)");
  addTraceOptions(*cmd_, o_);
}

int CheckSubcommand::execute() {
  if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
  return report::runTlmSession(o_);
}

}  // namespace hsvsim::app
