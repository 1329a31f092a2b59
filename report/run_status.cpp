#include "report/run_status.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "report/exit_code.h"
#include "report/output_directory.h"
#include "stimuli/output_file.h"

namespace hsvsim::report {

RunStatus::RunStatus(std::string out_dir, std::string command)
    : dir_(std::move(out_dir)),
      path_(dir_ + "/status.json"),
      command_(std::move(command)),
      since_(std::filesystem::file_time_type::clock::now() - std::chrono::seconds(2)) {
  nlohmann::json j = {{"command", command_}, {"status", "running"}, {"outputs", {"status.json"}}};
  stimuli::writeFileAtomically(path_, j.dump(2) + "\n");
}

RunStatus::~RunStatus() {
  if (finished_) return;
  // A destructor must not throw; should this write fail, "running" stays, which says as much.
  try {
    write("failed", -1, "the run ended without a result");
  } catch (...) {
  }
}

bool RunStatus::write(const std::string& status, int exit_code, const std::string& error) {
  nlohmann::json j = {{"command", command_}, {"status", status}, {"exit_code", exit_code}};
  if (!error.empty()) j["error"] = error;
  std::vector<std::string> outputs = outputsWrittenSince(dir_, since_);
  if (std::find(outputs.begin(), outputs.end(), "status.json") == outputs.end()) {
    outputs.push_back("status.json");
  }
  j["outputs"] = outputs;
  try {
    stimuli::writeFileAtomically(
        path_, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    return true;
  } catch (const std::runtime_error& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return false;
  }
}

int RunStatus::fail(int exit_code, const std::string& error) {
  std::cerr << "hsvsim: " << error << "\n";
  finished_ = true;
  write("failed", exit_code, error);
  return exit_code;
}

int RunStatus::complete(int exit_code) {
  finished_ = true;
  return write("complete", exit_code, "") ? exit_code : kExitOutput;
}

}  // namespace hsvsim::report
