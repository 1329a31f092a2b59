// `hsvsim run`, `hsvsim check` and `hsvsim` with no arguments: the TLM model checked
// against golden from the command line, deterministic outputs, and bad stimuli,
// configurations and arguments failing cleanly with no partial output.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "golden/frame_context.h"
#include "golden/shadow_renderer.h"
#include "golden/tile_grid.h"
#include "report/figure1.h"
#include "stimuli/stream_writer.h"
#include "support/cli_runner.h"
#include "support/report_csv.h"
#include "support/test_frames.h"

namespace hsvsim::test {
namespace {

namespace fs = std::filesystem;

std::string smallStream(const fs::path& dir) {
  fs::create_directories(dir);
  std::string path = (dir / "s.hsvb").string();
  stimuli::writeStream(path, {randomFrame(11, 128, 96), randomFrame(12, 128, 96)});
  return path;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(RunCli, RunIsBitExactAndDeterministic) {
  const fs::path dir = scratch("run");
  const std::string stream = smallStream(dir);
  std::string stats[2], csv[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = dir / ("out" + std::to_string(i));
    const CliResult r = runHsvsim("run --stream " + stream + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.out, "bit-exact vs golden"), 4u) << r.out;
    EXPECT_NE(r.out.find("PSV BW from PSV cache (MB)"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("SystemC"), std::string::npos) << "stdout holds the report only";
    for (const char* f : {"report.txt", "report.csv", "stats.json"}) {
      EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    // Images of the middle frame only (the second of two).
    char frame[32], other[32];
    std::snprintf(frame, sizeof frame, "frame_%04u", randomFrame(12, 128, 96).index);
    std::snprintf(other, sizeof other, "frame_%04u", randomFrame(11, 128, 96).index);
    for (const char* f : {"figure1.png", "depth.pfm", "h/stencil.pgm", "bf/shadow.pgm"}) {
      EXPECT_TRUE(fs::exists(out / frame / f)) << f;
    }
    EXPECT_FALSE(fs::exists(out / other));
    // The ratios of report.csv are the quotients of its values.
    std::istringstream csv_lines(slurp(out / "report.csv"));
    std::string header, row;
    std::getline(csv_lines, header);
    std::vector<std::vector<std::string>> rows;
    while (std::getline(csv_lines, row)) {
      std::vector<std::string> cells;
      std::istringstream cs(row);
      for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
      if (row.back() == ',') cells.emplace_back();
      rows.push_back(cells);
    }
    ASSERT_EQ(rows.size(), 4u);
    const std::vector<std::string> names = [&] {
      std::vector<std::string> n;
      std::istringstream hs(header);
      for (std::string cell; std::getline(hs, cell, ',');) n.push_back(cell);
      return n;
    }();
    auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    };
    for (const auto& cells : rows) {
      for (const auto& [ref, ratio_col, value_col] :
           {std::tuple{0, "bandwidth_ratio_vs_bf", "total_mb"},
            std::tuple{0, "pixels_ratio_vs_bf", "pixels_m"},
            std::tuple{1, "bandwidth_ratio_vs_db", "total_mb"},
            std::tuple{1, "pixels_ratio_vs_db", "pixels_m"}}) {
        const double expected = std::stod(rows[static_cast<std::size_t>(ref)][column(value_col)]) /
                                std::stod(cells[column(value_col)]);
        EXPECT_NEAR(std::stod(cells[column(ratio_col)]), expected, 1e-6 * expected)
            << cells[0] << " " << ratio_col;
      }
    }
    stats[i] = slurp(out / "stats.json");
    const auto j = nlohmann::json::parse(stats[i]);
    EXPECT_EQ(j["model"], "tlm");
    EXPECT_EQ(j["frames"].size(), 2u);
    EXPECT_EQ(j["algorithms"]["h"]["statistics"]["stage2.stencil_tiles_read"]["unit"], "tiles");
    csv[i] = slurp(out / "report.csv");
  }
  // The wall-clock time is apart (wall_time.json): stats.json is the same file.
  EXPECT_EQ(stats[0], stats[1]) << "two runs must give identical counters and times";
  EXPECT_EQ(csv[0], csv[1]);
}

// Progress goes to stderr, only when it is a terminal; stdout keeps the report alone.
TEST(RunCli, ProgressGoesToTheTerminalOnly) {
  const fs::path dir = scratch("progress");
  const std::string stream = smallStream(dir);
  CliResult r = runHsvsim("run --no-images --stream " + stream + " --out " + (dir / "a").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("elapsed"), std::string::npos) << "stderr is no terminal: " << r.err;
  EXPECT_EQ(r.out.find("elapsed"), std::string::npos);
  // On a terminal (script gives the command one), with stdout still going to a file.
  const fs::path tty = dir / "tty.txt", report = dir / "stdout.txt";
  const std::string command = std::string(HSVSIM_BINARY) + " run --no-images --stream " + stream +
                              " --out " + (dir / "b").string() + " > " + report.string();
  ASSERT_EQ(std::system(("script -qec '" + command + "' " + tty.string() + " >/dev/null").c_str()),
            0);
  EXPECT_NE(slurp(tty).find("frame 2 of 2"), std::string::npos) << slurp(tty);
  EXPECT_EQ(slurp(report).find("elapsed"), std::string::npos);
  EXPECT_NE(slurp(report).find("bit-exact vs golden"), std::string::npos);
  const std::string quiet_command = std::string(HSVSIM_BINARY) +
                                    " run --quiet --no-images --stream " + stream + " --out " +
                                    (dir / "c").string() + " > " + report.string();
  ASSERT_EQ(
      std::system(("script -qec '" + quiet_command + "' " + tty.string() + " >/dev/null").c_str()),
      0);
  EXPECT_EQ(slurp(tty).find("elapsed"), std::string::npos) << slurp(tty);
  r = runHsvsim("run --stream " + stream + " --images-frame 99 --out " + (dir / "d").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--images-frame 99: not a frame of the run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "d"));
}

TEST(RunCli, ResolutionOverridesTheScenes) {
  const fs::path dir = scratch("resolution");
  CliResult r = runHsvsim("run --scene simple --frames 1 --resolution 120x80 --no-images --out " +
                          (dir / "a").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 frame(s) at 120x80"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, "bit-exact vs golden"), 4u) << r.out;
  for (const char* bad : {"120", "120x0", "x80", "99999x80", "12ax80"}) {
    r = runHsvsim(std::string("run --scene simple --resolution ") + bad + " --out " +
                  (dir / "b").string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("is not WxH"), std::string::npos) << bad << ": " << r.err;
  }
  r = runHsvsim("run --stream " + smallStream(dir) + " --resolution 64x64 --out " +
                (dir / "b").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--resolution applies to scenes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "b"));
}

// stage2.depth_bounds_test=pixel: DB reads the depth of every pixel BF reads, so its Z
// bytes at the DRAM are BF's (the paper's Table 1), while the tile test's are fewer; DB
// processes the same pixels under both tests, and both are exact.
TEST(RunCli, DepthBoundsPixelTestGivesDbTheZTrafficOfBruteForce) {
  const fs::path dir = scratch("bounds_test");
  ReportCsv csv[2];
  for (int pixel = 0; pixel < 2; ++pixel) {
    const fs::path out = dir / (pixel ? "pixel" : "tile");
    const CliResult r = runHsvsim(
        "run --scene knights --frames 0 --resolution 320x256 --algorithm bf,db --no-images "
        "--set stage2.depth_bounds_test=" +
        std::string(pixel ? "pixel" : "tile") + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.out, "bit-exact vs golden"), 2u) << r.out;
    csv[pixel] = parseReportCsv(slurp(out / "report.csv"));
  }
  const ReportCsv &tile = csv[0], &pixel = csv[1];
  EXPECT_EQ(pixel.at("db").at("z_shadow_mb"), pixel.at("bf").at("z_shadow_mb"));
  EXPECT_LT(std::stod(tile.at("db").at("z_shadow_mb")), std::stod(tile.at("bf").at("z_shadow_mb")));
  EXPECT_EQ(pixel.at("db").at("pixels_m"), tile.at("db").at("pixels_m"));
  EXPECT_EQ(pixel.at("bf").at("total_mb"), tile.at("bf").at("total_mb"));
}

// stage2.depth_reads=undecided: a pair whose zmin / zmax decide every pixel's depth test reads
// no depth, so BF's Z bytes fall (to the paper's flat Z row, docs/validation.md) while the
// stencil bytes and every result stay; in both timing modes.
TEST(RunCli, UndecidedDepthReadsCutTheZTrafficAndKeepTheResults) {
  const fs::path dir = scratch("depth_reads");
  for (const char* timing : {"lt", "at"}) {
    ReportCsv csv[2];
    for (int undecided = 0; undecided < 2; ++undecided) {
      const fs::path out = dir / (std::string(timing) + (undecided ? "_undecided" : "_all"));
      const CliResult r = runHsvsim(
          "run --scene knights --frames 0 --resolution 320x256 --no-images --set "
          "pipeline.timing=" +
          std::string(timing) + " --set stage2.depth_reads=" + (undecided ? "undecided" : "all") +
          " --out " + out.string());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(count(r.out, "bit-exact vs golden"), 4u) << r.out;
      csv[undecided] = parseReportCsv(slurp(out / "report.csv"));
    }
    for (const char* algorithm : {"bf", "db", "h", "hdb"}) {
      SCOPED_TRACE(std::string(timing) + " " + algorithm);
      const auto &all = csv[0].at(algorithm), &undecided = csv[1].at(algorithm);
      EXPECT_LT(std::stod(undecided.at("z_shadow_mb")), std::stod(all.at("z_shadow_mb")));
      EXPECT_EQ(undecided.at("pixels_m"), all.at("pixels_m"));
      if (std::string(timing) == "lt") {
        EXPECT_EQ(undecided.at("stencil_shadow_mb"), all.at("stencil_shadow_mb"));
      }
    }
  }
}

TEST(RunCli, SubmissionOrderOverridesTheScenesAndKeepsTheModelExact) {
  const fs::path dir = scratch("order");
  CliResult r = runHsvsim(
      "run --scene knights --frames 0 --resolution 160x128 --algorithm bf,h --volume-order "
      "back_to_front --triangle-order silhouette_loop --no-images --out " +
      (dir / "a").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact vs golden"), 2u) << r.out;
  r = runHsvsim("run --scene simple --volume-order nearest --out " + (dir / "b").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--volume-order nearest: expected \"as_built\""), std::string::npos)
      << r.err;
  r = runHsvsim("golden --stream " + smallStream(dir) + " --triangle-order morton --out " +
                (dir / "c").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--triangle-order applies to scenes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "b"));
  EXPECT_FALSE(fs::exists(dir / "c"));
}

// Figure 1 from the TLM model: a PNG of 4 W x H whose third panel marks exactly the tiles
// Stage 1 called boundary for some volume (the golden model's, which Stage 1 matches).
TEST(RunCli, Figure1MarksExactlyTheBoundaryTiles) {
  const fs::path dir = scratch("figure1");
  const std::string stream = smallStream(dir);
  const CliResult r =
      runHsvsim("run --stream " + stream + " --algorithm h --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const golden::Frame frame = randomFrame(12, 128, 96);  // the run's middle frame
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04u", frame.index);
  int w = 0, h = 0, channels = 0;
  unsigned char* png =
      stbi_load((dir / "out" / name / "figure1.png").string().c_str(), &w, &h, &channels, 3);
  ASSERT_NE(png, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 4 * 128);
  EXPECT_EQ(h, 96);
  const golden::FrameContext ctx(frame);
  const golden::FrameResult expected =
      golden::renderShadows(ctx, {golden::Algorithm::Hierarchical, 8});
  const golden::TileGrid grid(128, 96, 8);
  std::uint64_t marked = 0, wrong = 0;
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;  // the file's top row first
    for (int x = 0; x < 128; ++x) {
      const unsigned char* px = &png[(static_cast<std::size_t>(row) * w + 2 * 128 + x) * 3];
      using report::Figure1Colors;
      const bool green = px[0] == Figure1Colors::kBoundary[0] &&
                         px[1] == Figure1Colors::kBoundary[1] &&
                         px[2] == Figure1Colors::kBoundary[2];
      const bool boundary = expected.tiles.boundary[grid.tileIndex(x / 8, y / 8)] != 0;
      wrong += green != boundary;
      marked += green;
    }
  }
  stbi_image_free(png);
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(marked, 0u);
}

// stats.json: every counter of every frame is one docs/accounting.md defines, all of them are
// there, and every module statistic has a value, a unit and a description.
// Golden and TLM write one schema (docs/cli.md, "stats.json"): per algorithm, each
// statistic with a unit, a description, a value per frame and a total that follows from them;
// the counters of golden/counters.h under their documented names in both, the TLM model's
// module statistics beside them.
TEST(RunCli, StatsJsonOfGoldenAndTlmFollowOneSchema) {
  const fs::path dir = scratch("stats");
  const std::string stream = smallStream(dir);
  const CliResult tlm =
      runHsvsim("run --no-images --stream " + stream + " --out " + (dir / "tlm").string());
  ASSERT_EQ(tlm.exit_code, 0) << tlm.err;
  const CliResult gold =
      runHsvsim("golden --no-images --stream " + stream + " --out " + (dir / "golden").string());
  ASSERT_EQ(gold.exit_code, 0) << gold.err;
  const std::string accounting = slurp(fs::path(HSVSIM_SOURCE_DIR) / "docs" / "accounting.md");
  std::set<std::string> documented;
  for (auto at = accounting.find('`'); at != std::string::npos;) {
    const auto end = accounting.find('`', at + 1);
    if (end == std::string::npos) break;
    documented.insert(accounting.substr(at + 1, end - at - 1));
    at = accounting.find('`', end + 1);
  }
  std::set<std::string> counters;
  golden::Counters c;
  golden::forEachCounter(c, [&](const char* name, golden::CounterUnit, const char*,
                                std::uint64_t&) { counters.insert(name); });
  std::size_t module_statistics = 0;
  for (const char* model : {"tlm", "golden"}) {
    const auto stats = nlohmann::json::parse(slurp(dir / model / "stats.json"));
    EXPECT_EQ(stats["model"], model);
    EXPECT_EQ(stats.contains("timing"), std::string(model) == "tlm") << model;
    EXPECT_EQ(stats["frames"].size(), 2u) << model;
    for (const auto& [key, alg] : stats["algorithms"].items()) {
      std::set<std::string> seen;
      for (const auto& [name, s] : alg["statistics"].items()) {
        const std::string at = std::string(model) + " " + key + " " + name;
        EXPECT_FALSE(s["unit"].get<std::string>().empty()) << at;
        EXPECT_FALSE(s["description"].get<std::string>().empty()) << at;
        ASSERT_EQ(s["per_frame"].size(), 2u) << at;
        const double first = s["per_frame"][0].get<double>();
        const double second = s["per_frame"][1].get<double>();
        const double total = s["total"].get<double>();
        // A sum, a maximum or a constant: the total is one of these of its frames.
        EXPECT_TRUE(total == first + second || total == std::max(first, second)) << at;
        if (counters.count(name) != 0) {
          EXPECT_TRUE(s["per_frame"][0].is_number_unsigned()) << at;
          seen.insert(name);
        } else if (name.find('.') != std::string::npos) {
          ++module_statistics;
        }
        if (name.find('.') == std::string::npos) {
          EXPECT_TRUE(documented.count(name)) << at << " is not in docs/accounting.md";
        }
      }
      EXPECT_EQ(seen, counters) << model << " " << key << ": every counter of golden/counters.h";
    }
  }
  EXPECT_GT(module_statistics, 400u) << "the TLM model's modules, in four pipelines";
}

// The report says which mode made its times and how far that mode is from the reference;
// stats.json names the mode.
TEST(RunCli, ReportNamesTheTimingModeOfItsTimes) {
  const fs::path dir = scratch("timing");
  const std::string stream = smallStream(dir);
  for (const char* mode : {"lt", "at"}) {
    const fs::path out = dir / mode;
    const CliResult r = runHsvsim("run --no-images --algorithm h --stream " + stream +
                                  " --set pipeline.timing=" + mode + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::size_t times = r.out.find("Simulated time per frame (ms)");
    ASSERT_NE(times, std::string::npos) << r.out;
    const std::size_t note = r.out.find("  Times: ", times);
    ASSERT_NE(note, std::string::npos) << r.out;
    const std::string expected = std::string(mode) == "lt"
                                     ? "  Times: loosely timed (pipeline.timing=lt)"
                                     : "  Times: approximately timed (pipeline.timing=at";
    EXPECT_EQ(r.out.compare(note, expected.size(), expected), 0) << r.out.substr(note, 120);
    EXPECT_NE(
        r.out.find(std::string(mode) == "lt" ? "docs/results.md" : "the reference for time", note),
        std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(slurp(out / "stats.json"))["timing"], mode);
  }
}

TEST(RunCli, CheckExitsZeroOnlyWhenBitExact) {
  const fs::path dir = scratch("check");
  const std::string stream = smallStream(dir);
  CliResult r = runHsvsim("check --stream " + stream);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact vs golden (2 frames)"), 4u) << r.out;
  // Degraded configurations are still exact.
  r = runHsvsim("check --stream " + stream +
                " --set memory_map.delay_stream_bytes=1024 --set memory_map.psv_buffers=1"
                " --set cache.psv.size_bytes=64 --set cache.psv.ways=1 --algorithm h,hdb");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact"), 2u) << r.out;
  // An algorithm named twice runs once.
  r = runHsvsim("check --stream " + stream + " --algorithm h,h,hdb,h");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact"), 2u) << r.out;
}

// `--inject` arms a deliberate model bug: the run says so, and check catches it; without it
// the same stream is exact; an unknown fault is a usage error naming the faults there are.
TEST(RunCli, InjectedFaultIsAnnouncedAndCaught) {
  const fs::path dir = scratch("inject");
  const std::string stream = smallStream(dir);
  CliResult r = runHsvsim("check --stream " + stream + " --algorithm h --inject stage2-skips-tile");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("fault stage2-skips-tile armed"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("H: MISMATCH"), std::string::npos) << r.out;
  // A dropped write-back matters once the line is read again from memory: small caches.
  r = runHsvsim(
      "check --stream " + stream +
      " --algorithm bf --set cache.stencil.size_bytes=256 --inject cache-drops-writeback");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = runHsvsim("check --stream " + stream + " --inject no-such-fault");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--inject no-such-fault: expected one of stage1-loses-boundary"),
            std::string::npos)
      << r.err;
  r = runHsvsim("run --stream " + stream + " --out " + (dir / "out").string() +
                " --inject no-such-fault");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "out")) << "a usage error makes no output";
}

TEST(RunCli, BadStimuliNameTheLine) {
  const fs::path dir = scratch("stimuli");
  fs::create_directories(dir);
  const std::string header = "hsvs 1\nframe 0 32 32\n";
  const std::string tri = "0 0 0 1 1 0 0 1 0 1 0 1\n";
  const struct {
    const char* name;
    std::string text;
    const char* message;
  } cases[] = {
      {"unclosed.hsvs", header + "bsv 1 zfail\nsv " + tri + "end_frame\n", ":5:"},
      {"outside.hsvs", header + "sv " + tri + "end_frame\n", ":3: 'sv' outside"},
      {"nan.hsvs", header + "bsv 1 zfail\nsv 0 0 nan 1 1 0 0 1 0 1 0 1\nesv\nend_frame\n", ":4:"},
  };
  for (const auto& c : cases) {
    const std::string path = (dir / c.name).string();
    std::ofstream(path) << c.text;
    const CliResult r = runHsvsim("check --stream " + path);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(path + c.message), std::string::npos) << c.name << ": " << r.err;
  }
}

TEST(RunCli, BadConfigurationNamesTheKeyAndWritesNothing) {
  const fs::path dir = scratch("config");
  const std::string stream = smallStream(dir);
  const fs::path out = dir / "out";
  const struct {
    std::string args;
    const char* message;
  } cases[] = {
      {"--set frame.tile_size=12", "frame.tile_size: must be 4, 8, 16 or 32"},
      {"--set stage1.tile_size=16", "stage1.tile_size: moved to frame.tile_size"},
      {"--set cache.l2.size_bytes=1", "cache.l2: unknown key"},
      {"--set stage2.smin_smax_bits=true", "stage2.smin_smax_bits: expected an unsigned integer"},
      {"--set dram.preset=ddr9", "dram.preset: must be ddr-2004, gddr3 or gddr6, not 'ddr9'"},
      {"--set stage3.x=1", "configuration.stage3: unknown key"},
      {"--config " + (dir / "missing.json").string(), "missing.json: cannot open for reading"},
      {"--config " + dir.string(), "config: is a directory"},
      // Bad-input campaign: a division by zero, and runs that could never finish.
      {"--set cache.z.ways=0", "cache.z.ways: must be 1..64"},
      {"--set cache.psv.line_bytes=0", "cache.psv.line_bytes: must be a power of two"},
      {"--set pipeline.watchdog_us=1e-7", "pipeline.watchdog_us: must be in [1, 1000000000]"},
      {"--set pipeline.watchdog_us=1e-30", "pipeline.watchdog_us: must be in [1, 1000000000]"},
      {"--set pipeline.clock_mhz=1e-12", "pipeline.clock_mhz: must be in [1, 100000]"},
      {"--set pipeline.clock_mhz=1e-300", "pipeline.clock_mhz: must be in [1, 100000]"},
      {"--config " + std::string(HSVSIM_SOURCE_DIR) +
           "/tests/data/bad_input/config_number_1e400.json",
       "config_number_1e400.json:3:23: not valid JSON: number overflow parsing '1e400'"},
      {"--config " + std::string(HSVSIM_SOURCE_DIR) +
           "/tests/data/bad_input/config_dram_data_rate_0.json",
       "dram.data_rate: must be 1, 2, 4 or 8"},
  };
  for (const auto& c : cases) {
    const CliResult r =
        runHsvsim("run --stream " + stream + " " + c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  std::ofstream(dir / "broken.json") << "{\"stage2\": ";
  const CliResult r = runHsvsim("run --stream " + stream + " --config " +
                                (dir / "broken.json").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("broken.json:1:12: not valid JSON"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// The VCD: a header with every signal declared, an initial value for each, increasing
// timestamps, the signals docs/waves.md lists, identical across runs, readable by GTKWave's
// vcd2fst; bounded by --vcd-window.
TEST(RunCli, VcdIsWellFormedDeterministicAndLoadsInGtkwave) {
  const fs::path dir = scratch("vcd");
  const std::string stream = smallStream(dir);
  std::string vcd[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path file = dir / ("w" + std::to_string(i) + ".vcd");
    const CliResult r = runHsvsim("run --stream " + stream + " --no-images --out " +
                                  (dir / "out").string() + " --vcd " + file.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // stdout is the report alone: no SystemC info line about the trace's time unit.
    EXPECT_EQ(r.out.rfind("hsvsim TLM model:", 0), 0u) << r.out;
    vcd[i] = slurp(file);
    EXPECT_FALSE(fs::exists(file.string() + ".partial.vcd"));
  }
  EXPECT_EQ(vcd[0], vcd[1]) << "two runs must give the same waves";
  const std::string& v = vcd[0];
  ASSERT_NE(v.find("$timescale"), std::string::npos);
  const auto defs_end = v.find("$enddefinitions");
  ASSERT_NE(defs_end, std::string::npos);
  std::set<std::string> declared, initial;
  std::istringstream in(v);
  std::string line;
  bool in_dump = false;
  double last_time = -1;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w0, width, id;
    words >> w0;
    if (w0 == "$var") {
      words >> width >> width >> id;
      declared.insert(id);
    } else if (w0 == "$dumpvars") {
      in_dump = true;
    } else if (w0 == "$end") {
      in_dump = false;
    } else if (in_dump && !line.empty()) {
      initial.insert(line[0] == 'b' ? line.substr(line.find(' ') + 1) : line.substr(1));
    } else if (!line.empty() && line[0] == '#') {
      const double t = std::stod(line.substr(1));
      EXPECT_GT(t, last_time) << line;
      last_time = t;
    }
  }
  EXPECT_GT(declared.size(), 100u);
  EXPECT_EQ(initial, declared) << "every declared signal has an initial value";
  for (const char* name : {" state ", " volume ", " occupancy ", " locked ", " read_hits ",
                           " read_misses ", " row_hits ", " row_misses ", " tiles_boundary ",
                           " tiles_lit ", " tiles_shadow ", " fs_skipped ", " delay_stream "}) {
    EXPECT_NE(v.find(name), std::string::npos) << name;
  }
  const std::string fst = (dir / "w0.fst").string();
  EXPECT_EQ(std::system(
                ("vcd2fst " + (dir / "w0.vcd").string() + " " + fst + " >/dev/null 2>&1").c_str()),
            0);
  EXPECT_TRUE(fs::exists(fst));

  // A window keeps the initial values at its start and nothing after its end.
  const fs::path windowed = dir / "window.vcd";
  CliResult r =
      runHsvsim("run --stream " + stream + " --no-images --out " + (dir / "out").string() +
                " --vcd " + windowed.string() + " --vcd-window 20us..40us");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string wv = slurp(windowed);
  EXPECT_NE(wv.find("#20000000\n$dumpvars\n"), std::string::npos);
  EXPECT_LT(wv.size(), v.size());
  std::istringstream win(wv);
  while (std::getline(win, line)) {
    if (!line.empty() && line[0] == '#') {
      EXPECT_GE(std::stod(line.substr(1)), 20e6) << line;
      EXPECT_LE(std::stod(line.substr(1)), 40e6) << line;
    }
  }

  // Bad windows and paths fail before any output.
  const fs::path none = dir / "none";
  for (const std::string& args :
       {std::string("--vcd ") + (none / "x.vcd").string() + " --vcd-window 2ms..1ms",
        std::string("--vcd-window 0..1ms"),
        std::string("--vcd ") + (none / "x.vcd").string() + " --vcd-frames 5..6"}) {
    std::string command = "run --stream " + stream + " --out " + (none / "out").string() + " ";
    command += args;
    r = runHsvsim(command);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(none / "out")) << args;
    EXPECT_FALSE(fs::exists(none / "x.vcd")) << args;
  }
  EXPECT_NE(r.err.find("--vcd-frames 5..6: not frames of the run"), std::string::npos) << r.err;
  r = runHsvsim("run --stream " + stream + " --out " + (none / "out").string() +
                " --vcd /proc/hsvsim_no/x.vcd");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_FALSE(fs::exists(none / "out"));
}

// The signals of the committed GTKWave view waves/`view` that are in `vcd`; a failure for
// each that is not.
std::size_t viewSignalsInVcd(const std::string& view_name, const std::string& vcd) {
  std::set<std::string> names;
  std::vector<std::string> scope;
  std::istringstream in(vcd);
  std::string line;
  while (std::getline(in, line) && line.find("$enddefinitions") == std::string::npos) {
    std::istringstream w(line);
    std::string kind, a, b, c, d;
    w >> kind >> a >> b >> c >> d;
    if (kind == "$scope") scope.push_back(b);
    if (kind == "$upscope") scope.pop_back();
    if (kind == "$var") {
      std::string path;
      for (const std::string& s : scope) path += s + ".";
      names.insert(path + d);
    }
  }
  std::istringstream view(slurp(fs::path(HSVSIM_SOURCE_DIR) / "waves" / view_name));
  std::size_t signals = 0;
  while (std::getline(view, line)) {
    if (line.empty() || std::string("[@-*").find(line[0]) != std::string::npos) continue;
    // "+{alias} name" shows the signal under its alias.
    const auto alias_end = line[0] == '+' ? line.find("} ") : std::string::npos;
    const std::string trace = alias_end == std::string::npos ? line : line.substr(alias_end + 2);
    const std::string name = trace.substr(0, trace.find('['));
    EXPECT_TRUE(names.count(name)) << "waves/" << view_name << ": " << name << " is not in the VCD";
    ++signals;
  }
  return signals;
}

TEST(RunCli, NoArgumentsRunsTheDefaultSceneOnTheModel) {
  const fs::path dir = scratch("default");
  fs::create_directories(dir);
  const CliResult r = runHsvsim("", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("hsvsim TLM model: scene knights"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, "bit-exact vs golden"), 4u) << r.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "stats.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "frame_0004" / "figure1.png")) << "the middle frame";
  // One line of functional coverage after the report.
  EXPECT_EQ(count(r.out, "Functional coverage: "), 1u) << r.out;
  EXPECT_NE(r.out.find("bins hit ("), std::string::npos) << r.out;
  // The waves of the first frame only: from 0 to the slowest pipeline's end of frame 0.
  const std::string vcd = slurp(dir / "waves" / "hsvsim.vcd");
  const auto stats = nlohmann::json::parse(slurp(dir / "out" / "stats.json"));
  double frame0_end_ps = 0;
  for (const auto& [key, alg] : stats["algorithms"].items()) {
    double end_ns = 0;
    for (const char* pass : {"prepass", "shadow", "lighting"}) {
      end_ns +=
          alg["statistics"][std::string("simulated_time.") + pass]["per_frame"][0].get<double>();
    }
    frame0_end_ps = std::max(frame0_end_ps, end_ns * 1e3);
  }
  const auto last = vcd.rfind("\n#");
  ASSERT_NE(last, std::string::npos);
  EXPECT_LE(std::stod(vcd.substr(last + 2)), frame0_end_ps + 1);

  // Every signal of the committed GTKWave view exists in these waves.
  EXPECT_GT(viewSignalsInVcd("hsvsim.gtkw", vcd), 20u);
}

TEST(RunCli, TheRtlViewShowsSignalsOfARunWithEveryRtlBlock) {
  const fs::path dir = scratch("rtl_view");
  fs::create_directories(dir);
  const CliResult r = runHsvsim("run --scene simple --frames 0 --algorithm h --no-images --out " +
                                    (dir / "out").string() + " --set rtl.all=true --vcd " +
                                    (dir / "rtl.vcd").string(),
                                dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "bit-exact vs golden"), 1u) << r.out;
  EXPECT_GT(viewSignalsInVcd("rtl.gtkw", slurp(dir / "rtl.vcd")), 60u);
}

}  // namespace
}  // namespace hsvsim::test
