#pragma once
// `hsvsim sweep --launcher slurm` (docs/exploration.md): the points of a sweep as one Slurm
// job array, each task running `hsvsim sweep SPEC --out DIR --point K` and writing the
// point's own done / failed marker, because Slurm forgets its jobs.

#include <cstddef>
#include <string>
#include <vector>

namespace hsvsim::sweep {

// sbatch's resource options; empty ones are left to the cluster's defaults.
struct SlurmOptions {
  std::string partition;
  std::string time_limit;  // sbatch --time, "MM", "HH:MM:SS", "D-HH"
  std::string memory;      // sbatch --mem per task, "2G"
  std::string account;
};

struct SlurmPoint {
  std::size_t index = 0;  // the point's number in the spec (--point K)
  std::string id;         // its directory under <dir>/points/
};

struct SlurmArray {
  std::string executable;  // absolute paths: tasks run wherever Slurm starts them
  std::string spec;
  std::string dir;
  std::string name;  // the job's name
  std::vector<SlurmPoint> points;
  unsigned max_running = 1;  // the array's %M
  SlurmOptions options;
};

// Throws config::InputError naming the option unless every resource option has the form
// sbatch takes (--time "MM", "MM:SS", "HH:MM:SS", "D-HH", "D-HH:MM", "D-HH:MM:SS"; --mem a
// size such as "2G"; --partition and --account names of letters, digits, '_', '-' and '.')
// and the paths the script names hold no control character, space or quote: a directive
// line cannot quote, and a newline would add a command to the script.
void checkSlurmArray(const SlurmArray& array);

// The batch script: one array task per point, its output in the point's log.txt, and a
// failed marker when the point ended without writing its own (killed, time limit).
std::string slurmJobScript(const SlurmArray& array);

// Writes the script to <dir>/slurm/job.sh, submits it with sbatch and returns the job id.
// Throws config::InputError with sbatch's message when the submission is refused.
std::string submitSlurmArray(const SlurmArray& array);

}  // namespace hsvsim::sweep
