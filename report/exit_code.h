#pragma once
// Exit codes of the command line (docs/cli.md).

namespace hsvsim::report {

enum ExitCode : int {
  kExitOk = 0,
  kExitMismatch = 1,  // a result is not bit-exact: H / DB vs BF (golden), the model vs golden;
                      // `diff`: the two results differ
  kExitUsage = 2,     // bad arguments, configuration or input
  kExitOutput = 3,    // an output could not be written
  kExitModel = 4,     // the TLM model stopped: deadlock, watchdog or an internal check
};

}  // namespace hsvsim::report
