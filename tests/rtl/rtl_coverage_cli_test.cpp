// --rtl-coverage from the command line (docs/rtl.md, "Coverage"): the RTL blocks' coverage
// builds run, Verilator's file is written where asked and read by verilator_coverage, each
// block is summarized, verify merges its seeds, and the RTL pins' coverpoints join
// --coverage; a run that cannot measure RTL coverage is refused before it starts.

#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/rtl_code_coverage.h"
#include "support/cli_runner.h"

namespace hsvsim::test {
namespace {

namespace fs = std::filesystem;

// "<block> lines H of N" of a summary line, as H.
std::size_t linesHit(const std::string& out, const std::string& block) {
  std::smatch m;
  const std::regex pattern(block + " lines ([0-9]+) of ([0-9]+)");
  return std::regex_search(out, m, pattern) ? std::stoul(m[1]) : 0;
}

TEST(RtlCoverageCli, RunWritesVerilatorsFileWithEachBlockSummarized) {
  const fs::path dir = scratch("rtl_coverage_run");
  fs::create_directories(dir);
  const std::string args =
      "run --scene simple --frames 0 --algorithm h,hdb --no-images "
      "--set rtl.all=true --coverage " +
      (dir / "coverage.json").string() + " --out " + (dir / "out").string() + " --rtl-coverage ";
  const CliResult r = runHsvsim(args + (dir / "rtl.dat").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* block : {"delay_stream", "psv_pool", "stage2_decide"}) {
    EXPECT_GT(linesHit(r.out, block), 0u) << block << ": " << r.out;
  }
  const std::string data = slurp(dir / "rtl.dat");
  EXPECT_EQ(data.rfind("# SystemC::Coverage-3\n", 0), 0u);
  // Verilator's own tool reads it and annotates every block's sources.
  const CliResult annotated =
      runShell(std::string(HSVSIM_VERILATOR_COVERAGE) + " --annotate " +
               (dir / "annotated").string() + " " + (dir / "rtl.dat").string());
  ASSERT_EQ(annotated.exit_code, 0) << annotated.err;
  EXPECT_NE(annotated.out.find("Total coverage ("), std::string::npos) << annotated.out;
  for (const char* source : {"delay_stream_writer.sv", "psv_hold_table.sv", "stage2_decide.sv"}) {
    EXPECT_TRUE(fs::exists(dir / "annotated" / source)) << source;
  }
  // The pins' coverpoints are in the functional coverage.
  const nlohmann::json coverage = nlohmann::json::parse(slurp(dir / "coverage.json"));
  std::uint64_t entries = 0;
  for (const auto& point : coverage["points"]) {
    if (point["name"] != "rtl.delay_stream.entry") continue;
    for (const auto& bin : point["bins"]) entries += bin["hits"].get<std::uint64_t>();
  }
  EXPECT_GT(entries, 0u);
  // The same run gives the same counts.
  const CliResult again = runHsvsim(args + (dir / "again.dat").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(dir / "again.dat"), data);
}

TEST(RtlCoverageCli, ARunWithoutAnRtlBlockOrWithAMutationIsRefused) {
  const fs::path dir = scratch("rtl_coverage_refused");
  fs::create_directories(dir);
  const std::string file = (dir / "rtl.dat").string();
  const std::string run = "run --scene simple --frames 0 --no-images --out " +
                          (dir / "out").string() + " --rtl-coverage " + file;
  CliResult r = runHsvsim(run);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rtl-coverage " + file + ": no RTL block runs"), std::string::npos)
      << r.err;
  r = runHsvsim(run + " --set rtl.all=true --inject rtl-delay-stream-off-by-one-head");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("runs a mutated block, which has no coverage build"), std::string::npos)
      << r.err;
  r = runHsvsim("verify --seeds 1..2 --out " + (dir / "verify").string() + " --rtl-coverage " +
                file);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no RTL block runs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "verify"));
}

// verify merges its seeds' files: every point counts at least what one seed counted, and
// the table names each block.
TEST(RtlCoverageCli, VerifyMergesItsSeeds) {
  const fs::path dir = scratch("rtl_coverage_verify");
  const auto run = [&](const std::string& seeds, const std::string& name) {
    return runHsvsim("verify --seeds " + seeds + " --set rtl.all=true -j 2 --out " +
                     (dir / name).string() + " --rtl-coverage " + (dir / (name + ".dat")).string());
  };
  const CliResult one = run("3..3", "one");
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  const CliResult four = run("1..4", "four");
  ASSERT_EQ(four.exit_code, 0) << four.out << four.err;
  EXPECT_NE(four.out.find("RTL code coverage: delay_stream lines "), std::string::npos) << four.out;
  const std::string table = slurp(dir / "four" / "rtl_coverage.txt");
  for (const char* block : {"delay_stream", "psv_pool", "stage2_decide"}) {
    EXPECT_NE(table.find(std::string("\n") + block + " "), std::string::npos) << table;
  }
  const report::CodeCoverage seed = report::readCodeCoverage((dir / "one.dat").string());
  report::CodeCoverage merged = report::readCodeCoverage((dir / "four.dat").string());
  const std::size_t points = merged.size();
  std::uint64_t before = 0;
  for (const report::CodeCoveragePoint& p : merged) before += p.count;
  std::uint64_t added = 0;
  for (const report::CodeCoveragePoint& p : seed) added += p.count;
  // Seed 3 is in 1..4: merging it again adds no point, and exactly its counts.
  report::mergeCodeCoverage(merged, seed);
  EXPECT_EQ(merged.size(), points);
  std::uint64_t after = 0;
  for (const report::CodeCoveragePoint& p : merged) after += p.count;
  EXPECT_EQ(after, before + added);
  EXPECT_GE(linesHit(four.out, "delay_stream"), linesHit(one.out, "delay_stream"));
}

}  // namespace
}  // namespace hsvsim::test
