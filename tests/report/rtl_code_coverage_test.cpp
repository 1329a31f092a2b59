// Verilator's coverage data as hsvsim reads, merges and summarizes it
// (report/rtl_code_coverage.h), on literal lines in Verilator's format.
#include "report/rtl_code_coverage.h"

#include <gtest/gtest.h>

#include <string>

#include "config/input_error.h"

namespace hsvsim::report {
namespace {

// A point line as Verilator writes it per instance.
std::string point(const std::string& file, int line, const std::string& page,
                  const std::string& comment, const std::string& hier, std::uint64_t count) {
  return "C '\001f\002" + file + "\001l\002" + std::to_string(line) + "\001n\0025\001page\002" +
         page + "\001o\002" + comment + "\001h\002" + hier + "' " + std::to_string(count) + "\n";
}

const std::string kHeader = "# SystemC::Coverage-3\n";

// Two pipelines' instances of the writer's and the reader's vertex history, which Verilator
// counts in one counter (the second instance registers zeros), and a line of each block.
const std::string kRun =
    kHeader +
    point("/rtl/vertex_history.sv", 47, "v_line/vertex_history", "if",
          "h.delay_stream.block.delay_stream.writer.history", 5) +
    point("/rtl/vertex_history.sv", 47, "v_line/vertex_history", "if",
          "hdb.delay_stream.block.delay_stream.reader.history", 0) +
    point("/rtl/vertex_history.sv", 47, "v_toggle/vertex_history", "next_q[0]",
          "h.delay_stream.block.delay_stream.writer.history", 3) +
    point("/rtl/vertex_history.sv", 47, "v_toggle/vertex_history", "next_q[1]",
          "h.delay_stream.block.delay_stream.writer.history", 0) +
    point("/rtl/vertex_history.sv", 47, "v_toggle/vertex_history", "next_q[2]",
          "h.delay_stream.block.delay_stream.writer.history", 0) +
    point("/rtl/psv_pool.sv", 91, "v_branch/psv_pool", "else", "h.psv_pool.block.psv_pool", 0) +
    point("/rtl/psv_pool.sv", 90, "v_line/psv_pool", "block", "h.psv_pool.block.psv_pool", 2) +
    point("/rtl/psv_pool.sv", 60, "v_toggle/psv_pool", "lock_valid_i", "h.psv_pool.block.psv_pool",
          0);

TEST(RtlCodeCoverage, AModulesInstancesAreOnePointUnderTheBlocksHierarchy) {
  const CodeCoverage points = parseCodeCoverage(kRun, "run.dat");
  ASSERT_EQ(points.size(), 7u);
  EXPECT_EQ(points[0].count, 5u);
  EXPECT_EQ(points[0].hier, "delay_stream.*");
  EXPECT_EQ(points[0].name.find("\001h\002"), std::string::npos);
  EXPECT_EQ(points[2].hier, "delay_stream.writer.history");
  EXPECT_EQ(points[4].hier, "psv_pool");
}

TEST(RtlCodeCoverage, EachBlockCountsItsLinesAndTheBitsThatChanged) {
  const std::vector<BlockCodeCoverage> blocks =
      summarizeCodeCoverage(parseCodeCoverage(kRun, "run.dat"));
  ASSERT_EQ(blocks.size(), 2u);
  const BlockCodeCoverage& stream = blocks[0];
  EXPECT_EQ(stream.block, "delay_stream");
  EXPECT_EQ(stream.lines, 1u);
  EXPECT_EQ(stream.lines_hit, 1u);
  EXPECT_EQ(stream.toggles, 3u);
  EXPECT_EQ(stream.toggles_hit, 1u);
  ASSERT_EQ(stream.toggles_missed.size(), 1u);
  EXPECT_EQ(stream.toggles_missed[0], "delay_stream.writer.history.next_q[1..2]");
  const BlockCodeCoverage& pool = blocks[1];
  EXPECT_EQ(pool.block, "psv_pool");
  EXPECT_EQ(pool.lines, 2u);
  EXPECT_EQ(pool.lines_hit, 1u);
  ASSERT_EQ(pool.lines_missed.size(), 1u);
  EXPECT_EQ(pool.lines_missed[0], "psv_pool.sv:91 (else)");
  EXPECT_EQ(pool.toggles_missed, std::vector<std::string>{"psv_pool.lock_valid_i"});
  EXPECT_EQ(codeCoverageSummaryLine(blocks),
            "RTL code coverage: delay_stream lines 1 of 1 (100%), toggles 1 of 3 (33%); psv_pool "
            "lines 1 of 2 (50%), toggles 0 of 1 (0%)");
  const std::string table = formatCodeCoverageTable(blocks);
  EXPECT_NE(table.find("psv_pool: lines and branches not hit:\n  psv_pool.sv:91 (else)"),
            std::string::npos)
      << table;
}

// A seed's file merged into a regression's adds counts point by point; the merged file,
// written in Verilator's format, reads back as it was.
TEST(RtlCodeCoverage, SeedsMergeByPointAndTheMergedFileReadsBack) {
  CodeCoverage merged = parseCodeCoverage(kRun, "seed_1.dat");
  const CodeCoverage second =
      parseCodeCoverage(kHeader +
                            point("/rtl/psv_pool.sv", 91, "v_branch/psv_pool", "else",
                                  "hdb.psv_pool.block.psv_pool", 4) +
                            point("/rtl/stage2_decide.sv", 120, "v_line/stage2_decide", "if",
                                  "h.stage2_decide.block.stage2_decide", 1),
                        "seed_2.dat");
  mergeCodeCoverage(merged, second);
  ASSERT_EQ(merged.size(), 8u);
  EXPECT_EQ(merged[4].count, 4u);
  EXPECT_EQ(merged[7].hier, "stage2_decide");
  const std::string text = formatCodeCoverage(merged);
  EXPECT_EQ(text.rfind(kHeader, 0), 0u);
  const CodeCoverage again = parseCodeCoverage(text, "merged.dat");
  EXPECT_EQ(formatCodeCoverage(again), text);
  EXPECT_EQ(summarizeCodeCoverage(again).size(), 3u);
}

// Malformed data names the file and the line.
TEST(RtlCodeCoverage, MalformedDataIsNamedWithItsLine) {
  const auto message = [](const std::string& text) {
    try {
      (void)parseCodeCoverage(text, "bad.dat");
    } catch (const config::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(""),
            "bad.dat: empty, expected \"# SystemC::Coverage-3\" (not a Verilator coverage file)");
  EXPECT_EQ(message("{}\n"),
            "bad.dat:1: expected \"# SystemC::Coverage-3\" (not a Verilator coverage file)");
  EXPECT_EQ(message(kHeader + "X 'a' 1\n"),
            "bad.dat:2: expected a point, C '<name>' <count> (not a Verilator coverage file)");
  EXPECT_EQ(message(kHeader + "C '\001f\002x' 12a\n"),
            "bad.dat:2: the count \"12a\" is not a number below 10^19 (not a Verilator coverage "
            "file)");
  EXPECT_EQ(message(kHeader + "C '\001f\002x' 99999999999999999999\n"),
            "bad.dat:2: the count \"99999999999999999999\" is not a number below 10^19 (not a "
            "Verilator coverage file)");
  EXPECT_EQ(message(kHeader + "C 'f' 1\n"),
            "bad.dat:2: a point's name starts with its first key (not a Verilator coverage file)");
}

}  // namespace
}  // namespace hsvsim::report
