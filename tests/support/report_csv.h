#pragma once
// report.csv of `hsvsim run` / `hsvsim golden` read back: one row per algorithm, each cell
// by its column name.

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hsvsim::test {

using ReportCsv = std::map<std::string, std::map<std::string, std::string>>;

inline std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Rows keyed by their first cell (the algorithm: bf, db, h, hdb).
inline ReportCsv parseReportCsv(const std::string& text) {
  std::istringstream lines(text);
  std::string header, line;
  std::getline(lines, header);
  const std::vector<std::string> names = csvCells(header);
  ReportCsv rows;
  while (std::getline(lines, line)) {
    const std::vector<std::string> cells = csvCells(line);
    if (cells.empty()) continue;
    auto& row = rows[cells[0]];
    for (std::size_t i = 0; i < cells.size() && i < names.size(); ++i) row[names[i]] = cells[i];
  }
  return rows;
}

}  // namespace hsvsim::test
