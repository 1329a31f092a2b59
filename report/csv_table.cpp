#include "report/csv_table.h"

#include <cstdio>
#include <stdexcept>

namespace hsvsim::report {
namespace {

std::string line(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csvField(fields[i]);
  }
  return out + "\n";
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> columns)
    : columns_(std::move(columns)), finished_(line(columns_)) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (!index_.emplace(columns_[i], i).second) {
      throw std::logic_error("CSV column " + columns_[i] + " declared twice");
    }
  }
}

void CsvTable::startRow() {
  if (started_) finished_ += line(row_);
  row_.assign(columns_.size(), std::string());
  started_ = true;
}

void CsvTable::set(const std::string& column, const std::string& value) {
  const auto it = index_.find(column);
  if (it == index_.end()) throw std::logic_error("CSV column " + column + " not in the header");
  if (!started_) throw std::logic_error("CSV field " + column + " set before a row");
  row_[it->second] = value;
}

void CsvTable::setNumber(const std::string& column, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  set(column, buf);
}

std::string CsvTable::text() const {
  return started_ ? finished_ + line(row_) : finished_;
}

std::string csvField(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
  std::string out = "\"";
  for (const char c : value) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace hsvsim::report
