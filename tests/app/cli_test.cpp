// The hsvsim command line: the default job, the golden command on a stream file, and bad
// arguments that must fail cleanly with no partial output.

#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "stimuli/stream_writer.h"
#include "support/cli_runner.h"
#include "support/test_frames.h"

namespace {

namespace fs = std::filesystem;
using hsvsim::test::scratch;

hsvsim::test::CliResult run(const std::string& args) {
  return hsvsim::test::runHsvsim(args);
}

TEST(Cli, GoldenOnAStreamWritesReportsImagesAndMatches) {
  const fs::path dir = scratch("golden");
  fs::create_directories(dir);
  const std::string stream = (dir / "s.hsvb").string();
  hsvsim::stimuli::writeStream(
      stream, {hsvsim::test::randomFrame(5, 96, 64), hsvsim::test::randomFrame(6, 96, 64)});
  const hsvsim::test::CliResult r =
      run("golden --stream " + stream + " --tile-size 16 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Shadow mask vs BF"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("px off"), std::string::npos) << r.out;
  for (const char* f : {"report.txt", "report.csv", "stats.json"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  }
  const auto frame = hsvsim::test::randomFrame(5, 96, 64).index;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04u", frame);
  for (const char* f : {"depth.pfm", "figure1.png", "bf/stencil.pgm", "bf/shadow.pgm",
                        "h/stencil.pgm", "hdb/shadow.pgm"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / name / f)) << f;
  }
  std::ifstream js(dir / "out" / "stats.json");
  const auto stats = nlohmann::json::parse(js);
  EXPECT_EQ(stats["tile_size"], 16);
  EXPECT_EQ(stats["frames"].size(), 2u);
  EXPECT_EQ(stats["algorithms"]["h"]["statistics"]["shadow_pixels_processed"]["per_frame"].size(),
            2u);
  EXPECT_EQ(stats["algorithms"]["bf"]["statistics"]["shadow_pixels_processed"]["unit"], "pixels");
  EXPECT_EQ(stats["algorithms"]["bf"]["statistics"]["mask_mismatches_vs_bf"]["total"], 0);
}

// --version names the project's version, the commit, the build type and SystemC's release;
// every result a run leaves carries the same version and commit.
TEST(Cli, VersionNamesTheBuildAndEveryResultCarriesIt) {
  const hsvsim::test::CliResult v = run("--version");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_match(v.out, m,
                       std::regex(R"(hsvsim (\S+) \(commit ([0-9a-f]{12}(-dirty)?|unknown), )"
                                  R"((\S+) build, SystemC 2\.3\.\d+\S*\)\n)")))
      << v.out;
  EXPECT_EQ(m[1], HSVSIM_PROJECT_VERSION);
  const fs::path dir = scratch("version");
  const hsvsim::test::CliResult r =
      run("golden --scene simple --frames 0 --resolution 64x48 "
          "--algorithm bf --no-images --out " +
          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream js(dir / "stats.json");
  const auto stats = nlohmann::json::parse(js);
  EXPECT_EQ(stats["hsvsim"]["version"], m[1].str());
  EXPECT_EQ(stats["hsvsim"]["commit"], m[2].str());
}

TEST(Cli, BadArgumentsFailWithClearErrors) {
  const fs::path dir = scratch("bad");
  hsvsim::test::CliResult r = run("golden --tile-size 12 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--tile-size 12"), std::string::npos) << r.err;
  r = run("golden --algorithm zz --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'zz'"), std::string::npos) << r.err;
  r = run("golden --stream /nonexistent.hsvs --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.hsvs: cannot open"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "report.txt"));
  r = run("golden --out /proc/hsvsim_cannot_write_here");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("/proc/hsvsim_cannot_write_here"), std::string::npos) << r.err;
}

TEST(Cli, ScenesRunAndBadSceneArgumentsFailCleanly) {
  const fs::path dir = scratch("scenes");
  hsvsim::test::CliResult r =
      run("golden --scene simple --frames 2..3 --no-images --out " + (dir / "ok").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 frame(s) at 1280x1024"), std::string::npos) << r.out;
  r = run("stimuli --scene box --frames 0..1 -o " + (dir / "box.hsvs").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frame 1: "), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "box.hsvs"));

  r = run("golden --scene atlantis --out " + (dir / "bad1").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("atlantis: no such scene"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad1")) << "a bad scene must leave no output directory";
  r = run("golden --scene simple --frames 5..9 --out " + (dir / "bad2").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has frames 0..7"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad2"));
  r = run("golden --scene simple --frames 3..1 --out " + (dir / "bad3").string());
  EXPECT_EQ(r.exit_code, 2);
  r = run("stimuli --scene simple --frames 0..99 -o " + (dir / "never.hsvs").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "never.hsvs"));
  EXPECT_FALSE(fs::exists(dir / "never.hsvs.partial"));
  std::ofstream(dir / "broken.json") << R"({"camera": {"path": []}})";
  r = run("golden --scene " + (dir / "broken.json").string() + " --out " + (dir / "bad4").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.json: camera.path"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad4"));
  r = run("golden --stream " + (dir / "absent.hsvs").string() + " --out " +
          (dir / "bad5").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent.hsvs: cannot open for reading"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad5"));
}

// The data (scenes, named configurations) are found at run time (config/data_directory.h):
// HSVSIM_DATA names them; one that holds none is refused, naming the variable, before any
// output; this build's data are found beside it without the variable.
// scripts/install_check.sh runs an installed hsvsim away from the build tree.
TEST(Cli, DataAreFoundByHsvsimDataOrBesideTheBinary) {
  const fs::path dir = scratch("data");
  fs::create_directories(dir / "empty");
  hsvsim::test::CliResult r =
      hsvsim::test::runHsvsim("golden --scene simple --frames 0 --out " + (dir / "bad").string(),
                              "", "HSVSIM_DATA=" + (dir / "empty").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("HSVSIM_DATA=" + (dir / "empty").string() + ": not a data directory of hsvsim"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
  r = hsvsim::test::runHsvsim(
      "run --config paper-2004 --scene simple --frames 0 --out " + (dir / "bad").string(), "",
      "HSVSIM_DATA=" + (dir / "empty").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a data directory of hsvsim"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
  r = run("golden --scene simple --frames 0 --no-images --out " + (dir / "ok").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(Cli, MalformedStreamNamesTheLine) {
  const fs::path dir = scratch("malformed");
  fs::create_directories(dir);
  const std::string stream = (dir / "bad.hsvs").string();
  std::ofstream(stream) << "hsvs 1\nframe 0 32 32\nsv 0 0 0 1 1 0 0 1 0 1 0 1\nend_frame\n";
  const hsvsim::test::CliResult r =
      run("golden --stream " + stream + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(stream + ":3: 'sv' outside"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.txt"));
}

}  // namespace
