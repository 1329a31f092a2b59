// The hsvsim command line (docs/cli.md): one subcommand chosen, its options parsed and
// checked, its library called; the exit code says how it ended (report/exit_code.h).

#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <systemc>

#include "app/check_subcommand.h"
#include "app/config_subcommand.h"
#include "app/diff_subcommand.h"
#include "app/golden_subcommand.h"
#include "app/run_subcommand.h"
#include "app/stimuli_subcommand.h"
#include "app/sweep_subcommand.h"
#include "app/verify_subcommand.h"
#include "config/build_info.h"
#include "report/exit_code.h"

namespace {

// `hsvsim --version`: the build's identity (config/build_info.h) and the SystemC it runs on.
std::string versionText() {
  const hsvsim::config::BuildInfo& b = hsvsim::config::buildInfo();
  return "hsvsim " + b.version + " (commit " + b.commit + ", " + b.build_type + " build, SystemC " +
         sc_core::sc_release() + ")";
}

int runCommandLine(int argc, char** argv) {
  using namespace hsvsim::app;
  CLI::App app{"hsvsim: hierarchical shadow volume hardware model (Aila & Akenine-Moller 2004)"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", versionText());
  GoldenSubcommand golden(app);
  RunSubcommand run(app);
  CheckSubcommand check(app);
  ConfigSubcommand config(app);
  StimuliSubcommand stimuli(app);
  SweepSubcommand sweep(app);
  VerifySubcommand verify(app);
  DiffSubcommand diff(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? hsvsim::report::kExitOk : hsvsim::report::kExitUsage;
  }
  if (stimuli.chosen()) return stimuli.execute();
  if (sweep.chosen()) return sweep.execute();
  if (verify.chosen()) return verify.execute();
  if (config.chosen()) return config.execute();
  if (diff.chosen()) return diff.execute();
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
    return hsvsim::report::kExitOutput;
  }
}
