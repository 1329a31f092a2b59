// scripts/validation_markdown.py: each Table 1 row per scene and algorithm beside the paper's,
// averaged over a point's frames, a ratio more than 30% off the paper's in bold, Section 6's
// BF / H and DB / H ratios, bytes per processed pixel, and one chart per scene linked relative
// to the page.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::scratch;
using hsvsim::test::slurp;

CliResult tables(const std::string& args) {
  return hsvsim::test::runShell(
      "/usr/bin/python3 " HSVSIM_SOURCE_DIR "/scripts/validation_markdown.py " + args);
}

const char* const kHeader =
    "point,id,status,scene,algorithm,frame,memory.dram.bytes_read.stencil,"
    "memory.dram.bytes_written.stencil,memory.dram.bytes_read.z,memory.dram.bytes_written.z,"
    "memory.dram.bytes_read.lighting,memory.dram.bytes_written.lighting,"
    "memory.dram.bytes_read.psv,memory.dram.bytes_written.psv,"
    "memory.dram.bytes_read.delay_stream,memory.dram.bytes_written.delay_stream,"
    "shadow_pixels_processed,shadow_stencil_reads,shadow_stencil_writes,shadow_z_reads,"
    "lighting_stencil_reads\n";

// Knights, paper-2004: BF's stencil 49 MB on average over two frames (the paper's 48.96),
// H's 2 MB (0.34 of the paper's 5.90); one point failed and is left out.
fs::path paperResults(const fs::path& dir) {
  fs::create_directories(dir);
  fs::path csv = dir / "paper.csv";
  std::ofstream(csv) << kHeader
                     << "0,a,done,paper-knights,bf,0,40000000,8000000,2000000,1000000,"
                        "800000,0,0,0,0,0,25000000,0,0,0,820000\n"
                        "0,a,done,paper-knights,bf,1,40000000,10000000,2000000,1000000,"
                        "800000,0,0,0,0,0,27000000,0,0,0,820000\n"
                        "1,b,done,paper-knights,h,0,1000000,1000000,2000000,0,100000,0,"
                        "35000,0,400000,0,3500000,3000000,2900000,1465000,165000\n"
                        "2,c,failed,paper-knights,db,,,,,,,,,,,,,,,,\n";
  return csv;
}

fs::path defaultResults(const fs::path& dir) {
  fs::create_directories(dir);
  fs::path csv = dir / "default.csv";
  std::ofstream(csv) << kHeader
                     << "0,a,done,paper-knights,bf,0,10000000,0,0,0,0,0,0,0,0,0,6000000,0,0,0,0\n";
  return csv;
}

TEST(ValidationMarkdown, RowsBesideThePaperWithRatiosOffByMoreThanThirtyPercentInBold) {
  const fs::path dir = scratch("validation_rows");
  const CliResult r = tables(paperResults(dir).string() + " " + defaultResults(dir).string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("### paper-knights"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| Stencil BW in shadow pass (MB) | BF | 49 | 49 | 1.00 | 10 | **0.20** |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| Stencil BW in shadow pass (MB) | H | 5.9 | 2 | **0.34** |"),
            std::string::npos)
      << r.out;
  // Total: 49 + 3 + 0.8 MB for BF; the failed DB point shows no value.
  EXPECT_NE(r.out.find("| Total bandwidth (MB) | BF | 52.8 | 52.8 | 1.00 |"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| Total bandwidth (MB) | DB | 22.5 | - |  |"), std::string::npos) << r.out;
}

TEST(ValidationMarkdown, SectionSixRatiosAreBruteForceAndDepthBoundsOverHierarchical) {
  const fs::path dir = scratch("validation_ratios");
  const CliResult r = tables(paperResults(dir).string() + " " + defaultResults(dir).string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Paper: 52.78 / 9.40 and 25.67 / 3.48; model: 52.8 / 4.535 and 26 / 3.5.
  EXPECT_NE(r.out.find("| paper-knights | bandwidth, BF / H | 5.61 | 11.64 |  |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| paper-knights | pixels, BF / H | 7.38 | 7.43 |  |"), std::string::npos)
      << r.out;
}

TEST(ValidationMarkdown, BytesPerProcessedPixelForTotalAndStencil) {
  const fs::path dir = scratch("validation_per_pixel");
  const CliResult r = tables(paperResults(dir).string() + " " + defaultResults(dir).string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Paper: 9.40 MB over 3.48 M pixels; model: 4.535 MB and 2 MB over 3.5 M pixels.
  EXPECT_NE(r.out.find("| paper-knights | H | total | 2.70 | 1.30 |  |"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| paper-knights | H | shadow-pass stencil | 1.70 | 0.57 |  |"),
            std::string::npos)
      << r.out;
}

TEST(ValidationMarkdown, IdealAccountingBesideTheCachedBytes) {
  const fs::path dir = scratch("validation_ideal");
  const CliResult r = tables(paperResults(dir).string() + " " + defaultResults(dir).string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // H: 3.0 + 2.9 M stencil accesses of a byte; 1.465 M depth reads of 2 bytes.
  EXPECT_NE(
      r.out.find("| paper-knights | Stencil BW in shadow pass (MB) | H | 5.9 | 5.9 | 1.00 | 2 "
                 "| **0.34** |"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| paper-knights | Z-buffer BW in shadow pass (MB) | H | 2.93 | 2.93 | "
                       "1.00 | 2 | **0.68** |"),
            std::string::npos)
      << r.out;
  // The lighting pass: 165,000 stencil values needed, 100,000 bytes through the cache.
  EXPECT_NE(r.out.find("| paper-knights | Stencil BW in lighting pass (MB) | H | 0.11 | 0.165 | "
                       "**1.50** | 0.1 | 0.91 |"),
            std::string::npos)
      << r.out;
}

TEST(ValidationMarkdown, ChartPerSceneLinkedFromThePage) {
  const fs::path dir = scratch("validation_charts");
  const CliResult r =
      tables(paperResults(dir).string() + " " + defaultResults(dir).string() + " --charts " +
             (dir / "images").string() + " --links-from " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("![paper-knights](images/validation-paper-knights.png)"), std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(dir / "images" / "validation-paper-knights.png").substr(0, 8),
            "\x89PNG\r\n\x1a\n");
  EXPECT_NE(slurp(dir / "images" / "validation-paper-knights.svg").find("<svg"), std::string::npos);
}

TEST(ValidationMarkdown, MissingColumnIsNamed) {
  const fs::path dir = scratch("validation_bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.csv") << "point,id,status,scene,algorithm\n0,a,done,paper-knights,bf\n";
  const CliResult r = tables((dir / "bad.csv").string() + " " + (dir / "bad.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("validation_markdown: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("no column lighting_stencil_reads"), std::string::npos) << r.err;
}

}  // namespace
