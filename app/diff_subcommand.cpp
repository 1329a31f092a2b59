#include "app/diff_subcommand.h"

#include <iostream>
#include <sstream>

#include "config/input_error.h"
#include "report/exit_code.h"
#include "sweep/run_diff.h"

namespace hsvsim::app {

DiffSubcommand::DiffSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand("diff", "Compare two run directories or two sweep directories")) {
  cmd_->add_option("A", a_, "The first run's or sweep's directory")->required();
  cmd_->add_option("B", b_, "The second run's or sweep's directory")->required();
  cmd_->add_option("--tolerance", tolerance_,
                   "Relative tolerance: values within it of each other are equal (0.01 = 1%)")
      ->check(CLI::Range(0.0, 1.0));
}

int DiffSubcommand::execute() {
  try {
    const sweep::DiffResult r = sweep::diffResults(a_, b_, sweep::DiffOptions{tolerance_});
    std::cout << r.text;
    std::ostringstream within;
    if (tolerance_ > 0) within << " (relative tolerance " << tolerance_ << ")";
    if (r.equal()) {
      std::cout << "hsvsim diff: equal, " << r.compared << " values compared" << within.str()
                << "\n";
      return report::kExitOk;
    }
    std::cout << "hsvsim diff: " << r.differing << " of " << r.compared << " values differ"
              << within.str() << "\n";
    return report::kExitMismatch;
  } catch (const config::InputError& e) {  // a damaged state file too (SweepStateError)
    std::cerr << "hsvsim: " << e.what() << "\n";
  }
  return report::kExitUsage;
}

}  // namespace hsvsim::app
