// The functional coverage layer (tlm/coverage.h) and its reports (report/coverage_report.h):
// points and crosses count their bins, a point registered twice must name the same bins,
// coverage files round-trip and merge bin by bin, and a regression that leaves a bin of its
// baseline empty is named.

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "config/input_error.h"
#include "report/coverage_report.h"
#include "tlm/coverage.h"
#include "verify/coverage_closure.h"

namespace hsvsim::verify {
namespace {

using report::coverageJson;
using report::CoverageSummary;
using report::coverageSummaryLine;
using report::readCoverage;
using report::summarize;

std::uint64_t hits(const CoverageData& d, const std::string& point, const std::string& bin) {
  for (const auto& p : d) {
    if (p.name != point) continue;
    for (const auto& b : p.bins) {
      if (b.name == bin) return b.hits;
    }
  }
  return 0;
}

TEST(Coverage, PointsAndCrossesCountTheirBins) {
  mem::CoverageModel m;
  mem::Coverpoint& p = m.point("unit.event", "events", {"a", "b"}, {"never"});
  mem::Coverpoint& x = m.cross("unit.a_x_b", "a cross", {"r0", "r1"}, {"c0", "c1", "c2"});
  p.sample(1);
  p.sample(1);
  p.sample(2);  // the illegal bin follows the legal ones
  x.sample(1, 2);
  const CoverageData d = m.snapshot();
  EXPECT_EQ(hits(d, "unit.event", "a"), 0u);
  EXPECT_EQ(hits(d, "unit.event", "b"), 2u);
  EXPECT_EQ(hits(d, "unit.a_x_b", "r1/c2"), 1u);
  EXPECT_EQ(d[1].bins.size(), 6u);
  const CoverageSummary s = summarize(d);
  EXPECT_EQ(s.bins, 8u);
  EXPECT_EQ(s.hit, 2u);
  EXPECT_EQ(s.illegal, std::vector<std::string>{"unit.event/never"});
  EXPECT_NE(
      coverageSummaryLine(d).find("2 of 8 bins hit (25%); ILLEGAL bins hit: unit.event/never"),
      std::string::npos)
      << coverageSummaryLine(d);
  // The same point again is the same point; with other bins it is a programming error.
  EXPECT_EQ(&m.point("unit.event", "events", {"a", "b"}, {"never"}), &p);
  EXPECT_THROW(m.point("unit.event", "events", {"a"}), std::logic_error);
}

TEST(Coverage, FilesRoundTripMergeAndNameTheBinsLost) {
  mem::CoverageModel m;
  mem::Coverpoint& p = m.point("unit.event", "events", {"a", "b", "c"});
  p.sample(0);
  const CoverageData one = m.snapshot();
  p.sample(1);
  const CoverageData two = m.snapshot();
  const auto path = std::filesystem::temp_directory_path() / "hsvsim_coverage_test.json";
  std::ofstream(path) << coverageJson(two).dump();
  const CoverageData read = readCoverage(path.string());
  EXPECT_EQ(hits(read, "unit.event", "a"), 1u);
  EXPECT_EQ(hits(read, "unit.event", "b"), 1u);
  CoverageData merged = one;
  mergeCoverage(merged, read);
  EXPECT_EQ(hits(merged, "unit.event", "a"), 2u);
  EXPECT_EQ(hits(merged, "unit.event", "b"), 1u);
  EXPECT_EQ(binsLost(two, one), std::vector<std::string>{"unit.event/b"});
  EXPECT_TRUE(binsLost(one, two).empty());
  EXPECT_NE(formatCoverageTable(one).find("1/3"), std::string::npos);
  std::ofstream(path) << R"({"format": "something else"})";
  EXPECT_THROW(readCoverage(path.string()), config::InputError);
  std::filesystem::remove(path);
}

// A bin the design cannot reach (report/coverage_waivers.h) is counted apart and listed with
// its reason, never as a hole; hit, it says its waiver is wrong.
TEST(Coverage, AWaivedBinIsListedWithItsReasonNotAsAHole) {
  mem::CoverageModel m;
  mem::Coverpoint& access =
      m.cross("cache.access", "each line access", {"z", "stencil"}, {"read_hit", "write_hit"});
  access.sample(0, 0);
  access.sample(1, 1);
  CoverageData d = m.snapshot();
  CoverageSummary s = summarize(d);
  EXPECT_EQ(s.bins, 3u);
  EXPECT_EQ(s.hit, 2u);
  EXPECT_EQ(s.waived, std::vector<std::string>{"cache.access/z/write_hit"});
  EXPECT_NE(coverageSummaryLine(d).find("2 of 3 bins hit (67%), 1 waived as unreachable, no "
                                        "illegal bin hit"),
            std::string::npos)
      << coverageSummaryLine(d);
  const std::string table = formatCoverageTable(d);
  EXPECT_NE(table.find("2/3     stencil/read_hit; z/write_hit (waived, unreachable: the Z unit"),
            std::string::npos)
      << table;
  const auto json = coverageJson(d);
  EXPECT_EQ(json["bins_waived"], 1u);
  EXPECT_NE(json["points"][0]["bins"][1]["waived"].get<std::string>().find("unreachable"),
            std::string::npos);

  access.sample(0, 1);
  d = m.snapshot();
  s = summarize(d);
  EXPECT_EQ(s.waived_hit, std::vector<std::string>{"cache.access/z/write_hit"});
  EXPECT_NE(coverageSummaryLine(d).find("WAIVED bins hit (their waivers are wrong): "
                                        "cache.access/z/write_hit"),
            std::string::npos);
  EXPECT_NE(formatCoverageTable(d).find("z/write_hit (WAIVED but hit: "), std::string::npos);
}

}  // namespace
}  // namespace hsvsim::verify
