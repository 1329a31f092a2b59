// The transaction trace keeps bounded memory for a trace of any length: rows past what it
// holds in memory are spilled to sorted files and merged back, and the CSV is the same as if
// every row had been held and stably sorted by time.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "tlm/transaction_trace.h"

namespace hsvsim::mem {
namespace {

TEST(TransactionTrace, SpilledRowsComeBackInTimeOrderTiesInRecordOrder) {
  TransactionTrace trace;
  // Three and a half files' worth, out of order the way temporal decoupling leaves them, with
  // many equal times: (time, the order recorded) is what the CSV must follow.
  const std::size_t rows = 3 * TransactionTrace::kRowsInMemory + 12345;
  std::vector<std::pair<double, std::size_t>> expected;
  std::uint64_t state = 7;
  for (std::size_t i = 0; i < rows; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double time = static_cast<double>((state >> 33) % 5000) * 0.25;
    trace.record(TracePair{time, "stage2", "boundary", static_cast<std::uint32_t>(i), 0});
    expected.emplace_back(time, i);
  }
  std::stable_sort(expected.begin(), expected.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string csv;
  trace.writeCsv([&](std::string_view bytes) { csv.append(bytes); });
  std::size_t line_start = csv.find('\n') + 1;
  ASSERT_EQ(csv.substr(0, line_start).rfind("time_ns,unit,", 0), 0u);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const std::size_t end = csv.find('\n', line_start);
    ASSERT_NE(end, std::string::npos) << "row " << k << " missing";
    const std::string line = csv.substr(line_start, end - line_start);
    const std::string volume = ",," + std::to_string(expected[k].second) + ",0,boundary";
    ASSERT_NE(line.find(volume), std::string::npos) << "row " << k << ": " << line;
    line_start = end + 1;
  }
  EXPECT_EQ(line_start, csv.size());
}

}  // namespace
}  // namespace hsvsim::mem
