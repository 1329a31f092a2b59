#pragma once
// One point of a sweep, run in the process the sweep (or Slurm) started for it
// (`hsvsim sweep SPEC --out DIR --point K`): the point's TLM session into its directory,
// then its record (sweep/sweep_state.h), which says whether it is done or why it failed.

#include <cstddef>
#include <string>

namespace hsvsim::sweep {

// Runs point `point` of `spec` into the sweep directory `dir`, whose sweep.json indexes it;
// returns the session's exit code (report/exit_code.h). Throws config::InputError when the
// spec or the index is wrong, or they no longer agree.
int runPoint(const std::string& spec, const std::string& dir, std::size_t point);

}  // namespace hsvsim::sweep
