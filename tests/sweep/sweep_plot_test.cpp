// scripts/plot_sweep.py: the metric averaged over each point's frames, one line per
// algorithm, written as PNG and SVG; a column the results do not have is an error naming it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::CliResult;
using hsvsim::test::scratch;
using hsvsim::test::slurp;

CliResult plot(const std::string& args) {
  return hsvsim::test::runShell("/usr/bin/python3 " HSVSIM_SOURCE_DIR "/scripts/plot_sweep.py " +
                                args);
}

fs::path results(const fs::path& dir) {
  fs::create_directories(dir);
  fs::path csv = dir / "results.csv";
  std::ofstream(csv) << "point,id,status,cache.psv.size_bytes,algorithm,frame,dram_psv_read\n"
                        "0,a,done,1024,h,0,100\n"
                        "0,a,done,1024,h,1,300\n"
                        "0,a,done,1024,bf,0,0\n"
                        "1,b,done,4096,h,0,20\n"
                        "1,b,done,4096,bf,0,0\n"
                        "2,c,failed,8192,,,\n";
  return csv;
}

TEST(SweepPlot, MeansPerPointOneLinePerAlgorithmAsPngAndSvg) {
  const fs::path dir = scratch("plot");
  const fs::path csv = results(dir);
  const CliResult r =
      plot(csv.string() + " --x cache.psv.size_bytes --y dram_psv_read --logx --print" + " --out " +
           (dir / "fig").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "h,1024,200\nh,4096,20\nbf,1024,0\nbf,4096,0\n");
  EXPECT_EQ(slurp(dir / "fig.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  const std::string svg = slurp(dir / "fig.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("cache.psv.size_bytes"), std::string::npos);
  EXPECT_NE(svg.find(">bf<"), std::string::npos);
}

TEST(SweepPlot, ColumnsJoinedByPlusArePlottedAsTheirSumUnderTheGivenLabel) {
  const fs::path dir = scratch("plot_sum");
  const fs::path csv = results(dir);
  const CliResult r = plot(csv.string() +
                           " --x cache.psv.size_bytes --y dram_psv_read+frame --where algorithm=h "
                           "--ylabel 'bytes and frames' --print --out " +
                           (dir / "sum").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Frame 0 (100 + 0) and frame 1 (300 + 1) of point 0, averaged; point 1 has frame 0 alone.
  EXPECT_EQ(r.out, "h,1024,200.5\nh,4096,20\n");
  EXPECT_TRUE(fs::exists(dir / "sum.png"));
  EXPECT_NE(slurp(dir / "sum.svg").find(">bytes and frames<"), std::string::npos);
}

TEST(SweepPlot, SameResultsGiveTheSameBytes) {
  const fs::path dir = scratch("plot_twice");
  const fs::path csv = results(dir);
  for (const char* name : {"first", "second"}) {
    ASSERT_EQ(plot(csv.string() + " --x cache.psv.size_bytes --y dram_psv_read --out " +
                   (dir / name).string())
                  .exit_code,
              0);
  }
  EXPECT_EQ(slurp(dir / "first.svg"), slurp(dir / "second.svg"));
  EXPECT_EQ(slurp(dir / "first.png"), slurp(dir / "second.png"));
}

TEST(SweepPlot, UnknownColumnIsNamed) {
  const fs::path csv = results(scratch("plot_bad"));
  const CliResult r = plot(csv.string() + " --x cache.psv.ways --y dram_psv_read");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no column cache.psv.ways"), std::string::npos) << r.err;
}

// results.csv is input: a row of the wrong length (which read as missing values and ended in
// a Python traceback), a FIFO, bytes that are not UTF-8, a non-finite value.
TEST(SweepPlot, MalformedResultsAreNamedWithTheirLine) {
  const fs::path dir = scratch("plot_malformed");
  fs::create_directories(dir);
  const struct {
    const char* name;
    std::string text, message;
  } cases[] = {
      {"short.csv", "point,algorithm,x,y\n0,h,1,2\n1,h,2\n",
       "short.csv:3: 3 fields where the header has 4"},
      {"binary.csv", "point,algorithm,x,y\n0,h,\xff,2\n", "binary.csv: not a CSV table"},
      {"nan.csv", "point,algorithm,x,y\n0,h,1,nan\n", "y: 'nan' is not a finite number"},
  };
  for (const auto& c : cases) {
    std::ofstream(dir / c.name) << c.text;
    const CliResult r =
        plot((dir / c.name).string() + " --x x --y y --out " + (dir / "fig").string());
    EXPECT_EQ(r.exit_code, 2) << c.name << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
  }
  const CliResult fifo = hsvsim::test::runShell("mkfifo " + (dir / "fifo.csv").string() +
                                                " && timeout 20 /usr/bin/python3 " HSVSIM_SOURCE_DIR
                                                "/scripts/plot_sweep.py " +
                                                (dir / "fifo.csv").string() + " --x x --y y");
  EXPECT_EQ(fifo.exit_code, 2) << "124 is the timeout: the FIFO was opened";
  EXPECT_NE(fifo.err.find("fifo.csv: not a regular file"), std::string::npos) << fifo.err;
}

// A Python without matplotlib (-S leaves out the site packages that hold Debian's) is told
// which Python has it, without a traceback.
TEST(SweepPlot, APythonWithoutMatplotlibIsToldWhichHasIt) {
  const CliResult r = hsvsim::test::runShell("/usr/bin/python3 -S " HSVSIM_SOURCE_DIR
                                             "/scripts/plot_sweep.py x.csv --x x --y y");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has no matplotlib; Debian's python3-matplotlib"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
}

// Axes labelled with the units of columns.json beside results.csv, shown in the unit asked
// for; a unit the column's is not convertible to is refused.
TEST(SweepPlot, AxesCarryTheirUnitsAndShowTheUnitAskedFor) {
  const fs::path dir = scratch("units");
  fs::create_directories(dir);
  std::ofstream(dir / "results.csv") << "point,id,status,cache.psv.size_bytes,algorithm,frame,"
                                        "frame_ns\n"
                                        "0,a,done,1024,h,0,2000000\n"
                                        "1,b,done,4096,h,0,1500000\n";
  std::ofstream(dir / "columns.json")
      << R"({"cache.psv.size_bytes": {"unit": "bytes", "description": "PSV cache"},
             "frame_ns": {"unit": "ns", "description": "frame time"}})";
  const std::string base = (dir / "results.csv").string() +
                           " --x cache.psv.size_bytes --y frame_ns --print --out " +
                           (dir / "fig").string();
  CliResult r = plot(base + " --x-unit kB --y-unit ms");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("h,1024,2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("h,4096,1.5\n"), std::string::npos) << r.out;
  const std::string svg = slurp(dir / "fig.svg");
  EXPECT_NE(svg.find("cache.psv.size_bytes (kB)"), std::string::npos);
  EXPECT_NE(svg.find("frame_ns, mean per frame (ms)"), std::string::npos);
  r = plot(base);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(dir / "fig.svg").find("cache.psv.size_bytes (bytes)"), std::string::npos);
  r = plot(base + " --y-unit kB");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--y-unit kB: frame_ns is in ns, which shows as ns, us, ms, s"),
            std::string::npos)
      << r.err;
}

}  // namespace
