#include "testbench/slurm_launcher.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "stimuli/input_error.h"
#include "testbench/child_process.h"
#include "testbench/output_file.h"

namespace hsvsim::testbench {
namespace {

namespace fs = std::filesystem;

// 'text' for the shell, with every ' written as '\''.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void addDirective(std::ostringstream& s, const char* option, const std::string& value) {
  if (!value.empty()) s << "#SBATCH --" << option << "=" << value << "\n";
}

// The shell's fallback marker: written only when the point's process ended without its own.
constexpr const char* kFallbackMarker = R"sh(code=$?
if [ ! -f "$out/point.json" ]; then
  if [ -n "$signalled" ]; then
    error="killed by signal 15 (Slurm ended the task: time limit or scancel)"; exit_code=-1
  elif [ "$code" -gt 128 ]; then
    error="killed by signal $((code - 128))"; exit_code=-1
  else
    error="exited $code without a result"; exit_code=$code
  fi
  printf '{"index": %s, "id": "%s", "status": "failed", "exit_code": %s, "error": "%s", "seconds": %s}\n' \
    "$point" "$id" "$exit_code" "$error" "$(($(date +%s) - start))" >"$out/point.json"
fi
exit "$code"
)sh";

}  // namespace

std::string slurmJobScript(const SlurmArray& a) {
  if (a.points.empty()) throw std::logic_error("a Slurm array needs at least one point");
  const std::string dir = shellQuoted(a.dir);
  std::ostringstream s;
  s << "#!/bin/sh\n";
  addDirective(s, "job-name", a.name);
  s << "#SBATCH --array=0-" << a.points.size() - 1 << "%" << a.max_running << "\n";
  addDirective(s, "output", a.dir + "/slurm/task-%a.out");
  s << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  addDirective(s, "partition", a.options.partition);
  addDirective(s, "time", a.options.time_limit);
  addDirective(s, "mem", a.options.memory);
  addDirective(s, "account", a.options.account);
  s << "# The points of the sweep in " << a.dir << ", one per array task; written by\n"
    << "# `hsvsim sweep --launcher slurm` (docs/exploration.md).\n"
    << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t task = 0; task < a.points.size(); ++task) {
    s << "  " << task << ") point=" << a.points[task].index << " id=" << a.points[task].id
      << " ;;\n";
  }
  s << "  *) echo \"hsvsim: array task $SLURM_ARRAY_TASK_ID is not a point of this sweep\" >&2;"
    << " exit 2 ;;\nesac\n"
    << "out=" << dir << "/points/$id\n"
    << "start=$(date +%s)\n"
    << "signalled=\n"
    << "trap 'signalled=1' TERM\n"
    << shellQuoted(a.executable) << " sweep " << shellQuoted(a.spec) << " --out " << dir
    << " --point \"$point\" >\"$out/log.txt\" 2>&1\n"
    << kFallbackMarker;
  return s.str();
}

std::string submitSlurmArray(const SlurmArray& a) {
  const fs::path slurm_dir = fs::path(a.dir) / "slurm";
  makeDirectories(slurm_dir.string());
  const std::string script = (slurm_dir / "job.sh").string();
  const std::string log = (slurm_dir / "sbatch.log").string();
  writeFileAtomically(script, slurmJobScript(a));
  ChildExit exit;
  try {
    exit = runChild({"sbatch", "--parsable", script}, log);
  } catch (const std::runtime_error& e) {
    throw stimuli::InputError(std::string(e.what()) +
                              "; --launcher slurm needs Slurm's sbatch on PATH");
  }
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string output = text.str();
  if (exit.exit_code != 0) {
    throw stimuli::InputError("sbatch refused " + script + ": " +
                              output.substr(0, output.find_last_not_of('\n') + 1));
  }
  std::string job = output.substr(0, output.find_first_of(";\n"));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    throw stimuli::InputError("sbatch gave no job id for " + script + ": " + output);
  }
  return job;
}

}  // namespace hsvsim::testbench
