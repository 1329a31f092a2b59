#pragma once
// A command's --out directory and the results already in it (docs/cli.md, "Output
// directories"): a directory never mixes two results. An earlier result of the same command
// is replaced whole, its outputs removed before the new ones are written, and the command
// says so; another command's result (or a sweep's, for run, golden and verify) is refused
// unless --force, which replaces it too. Only hsvsim's own outputs are ever removed: the
// names an earlier result's status.json lists, each one hsvsim writes; anything else in the
// directory is left as it is.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hsvsim::report {

// A result found in a directory: the command that made it ("run", "golden", "verify",
// "sweep") and its outputs, the entries of the directory it wrote.
struct EarlierResult {
  std::string command;
  std::vector<std::string> outputs;
};

// Whether `name` is an entry hsvsim writes into an output directory (status.json,
// stats.json, frame_0004, bottleneck, failures, ...).
bool isOutputName(const std::string& name);

// The result in `dir`: its status.json's (run, golden, verify), or a sweep's (sweep.json);
// nullopt when it holds neither. The outputs of a status.json that lists none are every
// output name the directory holds.
std::optional<EarlierResult> earlierResult(const std::filesystem::path& dir);

// Takes `dir` for `command`: refuses another command's result unless `force`, with a
// config::InputError that names it and --force; returns the result to replace (the same
// command's, or another's under --force), nullopt when there is none.
std::optional<EarlierResult> checkOutputDirectory(const std::filesystem::path& dir,
                                                  const std::string& command, bool force);

// Removes the outputs of `earlier` from `dir` and says so on stderr ("replacing the results
// of an earlier `hsvsim run` in DIR"). Throws std::runtime_error naming an output that cannot
// be removed.
void replaceEarlierResult(const std::filesystem::path& dir, const EarlierResult& earlier);

// checkOutputDirectory, then replaceEarlierResult of what it returns: what run, golden and
// verify do before they write.
void takeOutputDirectory(const std::filesystem::path& dir, const std::string& command, bool force);

// The output names in `dir` written at or after `since`: the outputs a status.json records.
std::vector<std::string> outputsWrittenSince(const std::filesystem::path& dir,
                                             std::filesystem::file_time_type since);

}  // namespace hsvsim::report
