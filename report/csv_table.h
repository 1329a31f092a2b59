#pragma once
// A CSV table written by column name: the header is declared first, each row sets the
// fields it has by their column, and a field a row does not set is left empty, so that no
// row is built by position or padded by hand (report.csv, a sweep's results.csv).

#include <string>
#include <unordered_map>
#include <vector>

namespace hsvsim::report {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);

  // Starts a row with every field empty.
  void startRow();
  // A field of the row started last. Throws std::logic_error for a column not in the header
  // or without a row started: the header is the table's contract.
  void set(const std::string& column, const std::string& value);
  // A number as "%.9g".
  void setNumber(const std::string& column, double value);

  // The header and every row, each line ended by "\n"; fields quoted where they must be.
  std::string text() const;

 private:
  std::vector<std::string> columns_;
  std::unordered_map<std::string, std::size_t> index_;
  std::string finished_;          // the header and the rows before the last
  std::vector<std::string> row_;  // the row started last
  bool started_ = false;
};

// A field as CSV writes it: quoted, with doubled quotes, when it holds a comma, a quote or
// a line break.
std::string csvField(const std::string& value);

}  // namespace hsvsim::report
