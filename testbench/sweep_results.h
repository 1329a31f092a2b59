#pragma once
// results.csv of a sweep (docs/exploration.md): one row per point, algorithm and frame, with
// every axis value beside every counter, the DRAM bytes by traffic class and the simulated
// times; a point that failed has one row with its status and error.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hsvsim::testbench {

// `index` is the sweep's sweep.json; each point's directory is <dir>/points/<id>.
std::string formatSweepResults(const std::string& dir, const nlohmann::json& index);

// A file the sweep wrote (sweep.json, point.json, a point's stats.json) read back; null when
// it is missing or not JSON.
nlohmann::json readSweepFile(const std::filesystem::path& path);

}  // namespace hsvsim::testbench
