#include "sweep/slurm_launcher.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "config/build_info.h"
#include "config/input_error.h"
#include "config/json_document.h"
#include "config/printable_text.h"
#include "stimuli/output_file.h"
#include "sweep/child_process.h"

namespace hsvsim::sweep {
namespace {

namespace fs = std::filesystem;

// 'text' for the shell, with every ' written as '\''.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

bool allOf(const std::string& text, const char* allowed) {
  return text.find_first_not_of(allowed) == std::string::npos;
}

constexpr const char* kDigits = "0123456789";

// One of sbatch's time formats: minutes, minutes:seconds, hours:minutes:seconds, days-hours,
// days-hours:minutes, days-hours:minutes:seconds.
bool isSlurmTime(const std::string& t) {
  auto numbers = [](const std::string& part, std::size_t most) {
    std::size_t fields = 0, start = 0;
    for (;;) {
      const std::size_t colon = part.find(':', start);
      const std::string field =
          part.substr(start, colon == std::string::npos ? colon : colon - start);
      if (field.empty() || field.size() > 6 || !allOf(field, kDigits)) return std::size_t{0};
      ++fields;
      if (colon == std::string::npos) return fields <= most ? fields : std::size_t{0};
      start = colon + 1;
    }
  };
  const std::size_t dash = t.find('-');
  if (dash == std::string::npos) return numbers(t, 3) > 0;
  const std::string days = t.substr(0, dash);
  return !days.empty() && days.size() <= 4 && allOf(days, kDigits) &&
         numbers(t.substr(dash + 1), 3) > 0;
}

bool isSlurmMemory(const std::string& m) {
  const std::size_t digits = m.find_first_not_of(kDigits);
  if (digits == 0 || m.empty() || digits > 12) return false;
  return digits == std::string::npos ||
         (digits + 1 == m.size() && std::string("KMGTkmgt").find(m[digits]) != std::string::npos);
}

bool isSlurmName(const std::string& n) {
  return n.size() <= 64 &&
         allOf(n, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.");
}

// A path a directive line may hold as it is.
bool isPlainPath(const std::string& p) {
  for (const char c : p) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f || c == ' ' || c == '\'' || c == '"' || c == '\\') return false;
  }
  return true;
}

void addDirective(std::ostringstream& s, const char* option, const std::string& value) {
  if (!value.empty()) s << "#SBATCH --" << option << "=" << value << "\n";
}

// The shell's fallback marker: written only when the point's process ended without its own,
// with the stamp of the hsvsim that wrote the script (its version and commit hold no
// character printf or the shell's quotes would read: config/build_id.cmake).
std::string fallbackMarker() {
  const std::string stamp =
      "\"" + std::string(config::kBuildStampKey) + "\": " + config::buildStamp().dump();
  return R"sh(code=$?
if [ ! -f "$out/point.json" ]; then
  if [ -n "$signalled" ]; then
    error="killed by signal 15 (Slurm ended the task: time limit or scancel)"; exit_code=-1
  elif [ "$code" -gt 128 ]; then
    error="killed by signal $((code - 128))"; exit_code=-1
  else
    error="exited $code without a result"; exit_code=$code
  fi
  printf '{"index": %s, "id": "%s", "status": "failed", "exit_code": %s, "error": "%s", "seconds": %s, )sh" +
         stamp + R"sh(}\n' \
    "$point" "$id" "$exit_code" "$error" "$(($(date +%s) - start))" >"$out/point.json"
fi
exit "$code"
)sh";
}

}  // namespace

void checkSlurmArray(const SlurmArray& a) {
  const SlurmOptions& o = a.options;
  auto refuse = [](const std::string& option, const std::string& value, const char* expected) {
    throw config::InputError(option + " '" + config::printableText(value) + "': expected " +
                             expected);
  };
  if (!o.time_limit.empty() && !isSlurmTime(o.time_limit)) {
    refuse("--time", o.time_limit, "MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS");
  }
  if (!o.memory.empty() && !isSlurmMemory(o.memory)) {
    refuse("--mem", o.memory, "a size such as 2048, 500M or 2G");
  }
  if (!o.partition.empty() && !isSlurmName(o.partition)) {
    refuse("--partition", o.partition, "a name of letters, digits, '_', '-' and '.'");
  }
  if (!o.account.empty() && !isSlurmName(o.account)) {
    refuse("--account", o.account, "a name of letters, digits, '_', '-' and '.'");
  }
  for (const auto& [what, path] : {std::pair{"--out", &a.dir},
                                   {"the spec's path", &a.spec},
                                   {"hsvsim's path", &a.executable}}) {
    if (!isPlainPath(*path)) {
      refuse(what, *path,
             "for --launcher slurm, a path without spaces, quotes or control characters");
    }
  }
}

std::string slurmJobScript(const SlurmArray& a) {
  if (a.points.empty()) throw std::logic_error("a Slurm array needs at least one point");
  const std::string dir = shellQuoted(a.dir);
  std::ostringstream s;
  s << "#!/bin/sh\n";
  std::string name = a.name;
  for (char& c : name) c = isSlurmName(std::string(1, c)) ? c : '_';
  addDirective(s, "job-name", name);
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
    << fallbackMarker();
  return s.str();
}

std::string submitSlurmArray(const SlurmArray& a) {
  const fs::path slurm_dir = fs::path(a.dir) / "slurm";
  stimuli::makeDirectories(slurm_dir.string());
  const std::string script = (slurm_dir / "job.sh").string();
  const std::string log = (slurm_dir / "sbatch.log").string();
  stimuli::writeFileAtomically(script, slurmJobScript(a));
  ChildExit exit;
  try {
    exit = runChild({"sbatch", "--parsable", script}, log);
  } catch (const std::runtime_error& e) {
    throw config::InputError(std::string(e.what()) +
                             "; --launcher slurm needs Slurm's sbatch on PATH");
  }
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string output = text.str();
  if (exit.exit_code != 0) {
    throw config::InputError("sbatch refused " + script + ": " +
                             output.substr(0, output.find_last_not_of('\n') + 1));
  }
  std::string job = output.substr(0, output.find_first_of(";\n"));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    throw config::InputError("sbatch gave no job id for " + script + ": " + output);
  }
  return job;
}

}  // namespace hsvsim::sweep
