// `hsvsim verify`: a regression of constrained-random seeds against the golden model, each
// injected fault caught within a stated number of seeds at a pixel the fault changed, a
// failing seed reproduced by the command it prints and shrunk to a smaller stream that still
// fails, and bad arguments failing cleanly before any output.

#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"

namespace hsvsim::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Faults are caught within this many seeds with the default weights (docs/verification.md).
constexpr int kSeedsToCatchAFault = 20;

Json summaryOf(const fs::path& out) {
  return Json::parse(slurp(out / "summary.json"));
}

// The line of a file that starts with `prefix`, with "hsvsim" replaced by the binary.
// The line of `file` that runs `subcommand`, as printed: this build's hsvsim by its absolute
// path, to be run from another directory.
std::string commandIn(const fs::path& file, const std::string& subcommand) {
  const std::string prefix = std::string(HSVSIM_BINARY) + " " + subcommand;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) return "cd / && " + line;
  }
  return "false";
}

std::size_t svLines(const fs::path& stream) {
  std::istringstream in(slurp(stream));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind("sv ", 0) == 0;
  return n;
}

TEST(VerifyCli, SeedsPassAndTheSummaryIsWritten) {
  const fs::path out = scratch("pass");
  const CliResult r = runHsvsim("verify --seeds 1..30 -j 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("seeds 1..30: 30 run, 30 passed, 0 failed"), std::string::npos) << r.out;
  const Json s = summaryOf(out);
  EXPECT_EQ(s["run"], 30);
  EXPECT_TRUE(s["failed"].empty());
  EXPECT_EQ(Json::parse(slurp(out / "status.json"))["status"], "complete");
  EXPECT_FALSE(fs::exists(out / "running")) << "passing seeds leave nothing behind";
}

// The user's --set wins over the generator's settings, and the generator's are fitted to
// it: a pinned tile size with the shared sample (whose clear blocks the generator draws for
// its own tile sizes) runs every seed, and the shared sample's seeds hold closed volumes
// only (docs/verification.md, "Constraints"). Before the fitting, seed 68 of this range
// stopped with a configuration error; before the closed-volume rule, seed 99 (with a drawn
// shared sample) failed in a plain regression.
TEST(VerifyCli, UserSettingsPinTheirKeysAndTheSharedSampleGetsClosedVolumes) {
  const fs::path out = scratch("pinned");
  const CliResult r = runHsvsim(
      "verify --seeds 60..130 -j 2 --set stage1.shared_sample=true --set frame.tile_size=8 --out " +
      out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("71 run, 71 passed"), std::string::npos) << r.out;
}

TEST(VerifyCli, BadArgumentsFailBeforeAnyOutput) {
  const fs::path out = scratch("bad");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"", "verify needs --seeds"},
           {"--seeds 5..2", "--seeds 5..2"},
           {"--seeds 1 --weight nope=1", "--weight nope"},
           {"--seeds 1 --weight stimulus.zpass=2",
            "--weight stimulus.zpass=2: expected a number in"},
           {"--seeds 1 --set frame.tile_size=5", "frame.tile_size"},
           {"--seeds 1 --inject nope", "--inject nope: expected one of"},
           {"--seeds 1 --max-failures 0", "--max-failures"},
           {"--seeds 1 --algorithm x", "--algorithm 'x'"}}) {
    const CliResult r = runHsvsim("verify " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(VerifyCli, ListWeightsNamesEveryWeight) {
  const CliResult r = runHsvsim("verify --list-weights --weight stimulus.wrap=0.75");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name :
       {"stimulus.infinite", "stimulus.near_crossing", "stimulus.wrap", "stimulus.aligned",
        "configuration.tile_size", "configuration.tiny_delay_stream", "large_frame"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  EXPECT_NE(r.out.find("0.75"), std::string::npos) << r.out;
}

class InjectedFault : public testing::TestWithParam<std::string> {};

// The names a listing prints, one a line in its first column.
std::vector<std::string> namesListedBy(const std::string& command) {
  std::vector<std::string> names;
  std::istringstream lines(runHsvsim(command).out);
  for (std::string line; std::getline(lines, line);)
    names.push_back(line.substr(0, line.find(' ')));
  return names;
}

// The faults the binary can arm.
std::vector<std::string> everyFault() {
  return namesListedBy("verify --list-faults");
}

// The RTL mutations the binary can arm.
std::vector<std::string> everyMutation() {
  return namesListedBy("verify --list-mutations");
}

// Caught within the stated seeds; where the scoreboard names a pixel, the same stream and
// settings without the fault are exact, so the fault is what changed that pixel.
TEST_P(InjectedFault, IsCaughtWithinTheStatedSeedsAtAPixelItChanged) {
  const std::string& name = GetParam();
#ifdef HSVSIM_SANITIZE
  // A lost DRAM write mostly stops the model, by an exception out of a SystemC thread:
  // SystemC's coroutines carry no AddressSanitizer fiber annotations, and ASan reports the
  // unwinding as a stack-buffer-overflow in its own __asan_handle_no_return (as in
  // OutputSafety.ModelRunFailingPartWaySaysSoInItsStatus). The other faults end in
  // mismatches and run under the sanitizers.
  if (name == "dram-loses-write") GTEST_SKIP() << "false positive of ASan on SystemC's coroutines";
#endif
  const fs::path out = scratch("fault_" + name);
  const CliResult r =
      runHsvsim("verify --seeds 1.." + std::to_string(kSeedsToCatchAFault) + " --inject " + name +
                " --no-shrink --max-failures 1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  const Json failure = summaryOf(out)["failed"][0];
  const std::string kind = failure["kind"];
  EXPECT_TRUE(kind == "mismatch" || kind == "model stopped") << kind;
  const fs::path dir = out / "failures" / ("seed_" + failure["seed"].dump());
  const std::string with_fault = commandIn(dir / "reproduce.txt", "check");
  CliResult again = runShell(with_fault);
  EXPECT_EQ(again.exit_code, kind == "mismatch" ? 1 : 4) << with_fault << again.err;
  if (kind == "mismatch") {
    const std::regex pixel(R"(first at pixel \((\d+), (\d+)\)[^:]*: expected (\d+), got (\d+))");
    std::smatch m;
    const std::string message = failure["message"];
    ASSERT_TRUE(std::regex_search(message, m, pixel)) << message;
    EXPECT_NE(m[3], m[4]);
  }
  const std::string without = with_fault.substr(0, with_fault.find(" --inject"));
  again = runShell(without);
  EXPECT_EQ(again.exit_code, 0) << without << again.err;
}

INSTANTIATE_TEST_SUITE_P(Faults, InjectedFault, testing::ValuesIn(everyFault()),
                         [](const testing::TestParamInfo<std::string>& fault) {
                           std::string n = fault.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

// An RTL mutation runs its block's mutated Verilation in place of the unit, with no rtl.*
// set: verify catches each within seeds 1..100, and the run says where the RTL first
// disagreed with its TLM twin, or what stopped it.
class RtlMutation : public testing::TestWithParam<std::string> {};

TEST_P(RtlMutation, IsCaughtWithinAHundredSeeds) {
  const std::string& name = GetParam();
#ifdef HSVSIM_SANITIZE
  // Each stops the model by an exception out of a SystemC thread, which ASan misreads (a
  // stack-buffer-overflow in its sigaltstack interceptor), as for dram-loses-write above.
  GTEST_SKIP() << "false positive of ASan on SystemC's coroutines";
#endif
  const fs::path out = scratch("mutation_" + name);
  const CliResult r = runHsvsim("verify --seeds 1..100 --inject " + name +
                                " --no-shrink --max-failures 1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  const Json failure = summaryOf(out)["failed"][0];
  const std::string message = failure["message"];
  EXPECT_EQ(failure["kind"], "model stopped") << message;
  // The block's own assertion, or the check against its TLM twin, names the place.
  EXPECT_TRUE(message.find("the RTL and its TLM twin disagree first at ") != std::string::npos ||
              message.find("an RTL assertion failed at the rising edge of ") != std::string::npos)
      << message;
  // What catches each (docs/rtl.md, "Mutations"): the check against the TLM twin, at the
  // place it names, or the block's own assertion, by its label.
  const std::map<std::string, std::string> caught_by{
      {"rtl-stage2-decide-flipped-comparison",
       "stage2_decide: the RTL and its TLM twin disagree first at frame "},
      {"rtl-stage2-decide-per-pixel-when-lit",
       "stage2_decide: the RTL and its TLM twin disagree first at frame "},
      {"rtl-stage2-decide-boundary-from-psv-stencil", "stage2_decide.shadow_only_when_classified"},
      {"rtl-delay-stream-off-by-one-head", "delay_stream.head_in_ring"},
      {"rtl-delay-stream-stuck-write-valid",
       "delay_stream: the RTL and its TLM twin disagree first at ring entry "},
      {"rtl-delay-stream-overruns-by-a-beat", "delay_stream.never_overrun"},
      {"rtl-delay-stream-frees-a-beat-too-many",
       "delay_stream: the RTL and its TLM twin disagree first at the reader's answer "},
      {"rtl-delay-stream-counts-writes-twice", "delay_stream.filled_within_used"},
      {"rtl-psv-pool-highest-free-buffer",
       "psv_pool: the RTL and its TLM twin disagree first at Stage 1's lock"},
      {"rtl-psv-pool-stage2-ignores-stage1-holds", "psv_pool.line_held_by_both"},
  };
  ASSERT_EQ(caught_by.count(name), 1u) << name << " has no entry here";
  EXPECT_NE(message.find(caught_by.at(name)), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Mutations, RtlMutation, testing::ValuesIn(everyMutation()),
                         [](const testing::TestParamInfo<std::string>& mutation) {
                           std::string n = mutation.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

// --list-faults and --list-mutations list what --inject accepts: a name it does not know is
// refused naming exactly the listed ones, in their order, and each fault's line says how
// often it fires.
TEST(VerifyCli, ListFaultsIsWhatInjectAccepts) {
  const CliResult list = runHsvsim("verify --list-faults");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  std::string names;
  for (const std::string& name : everyFault()) names += (names.empty() ? "" : ", ") + name;
  const std::vector<std::string> mutations = everyMutation();
  EXPECT_EQ(mutations.size(), 10u);
  for (const std::string& name : mutations) names += ", " + name;
  EXPECT_NE(names.find("stage1-loses-boundary"), std::string::npos) << list.out;
  EXPECT_NE(names.find("dram-loses-write"), std::string::npos) << list.out;
  std::istringstream lines(list.out);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_TRUE(std::regex_search(line, std::regex("^[a-z0-9-]+ +1 in [0-9]+ +[^ ]"))) << line;
  }
  const CliResult bad = runHsvsim("check --stream /dev/null --inject no-such-fault");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--inject no-such-fault: expected one of " + names + "\n"),
            std::string::npos)
      << bad.err;
}

std::uint64_t binHits(const Json& coverage, const std::string& point, const std::string& bin) {
  for (const Json& p : coverage["points"]) {
    if (p["name"] != point) continue;
    for (const Json& b : p["bins"]) {
      if (b["name"] == bin) return b["hits"].get<std::uint64_t>();
    }
  }
  ADD_FAILURE() << "no bin " << point << "/" << bin;
  return 0;
}

// The units sample what they do: the tile size's column of the Appendix A cases only, depth
// bounds only for H+DB, the full ring with a tiny delay stream; `run` prints the summary.
TEST(VerifyCli, CoverageIsSampledWhereTheEventHappens) {
  const fs::path dir = scratch("sampled");
  fs::create_directories(dir);
  const std::string stream = (dir / "s.hsvs").string();
  ASSERT_EQ(runHsvsim("stimuli --scene simple --frames 0..0 -o " + stream).exit_code, 0);
  const std::string h = (dir / "h.json").string(), hdb = (dir / "hdb.json").string();
  ASSERT_EQ(runHsvsim("check --stream " + stream +
                      " --algorithm h --set frame.tile_size=16 --coverage " + h)
                .exit_code,
            0);
  const Json ch = Json::parse(slurp(h));
  std::uint64_t at16 = 0;
  for (const char* c : {"boundary", "uncounted_side", "counted_inside_front_facing",
                        "counted_inside_back_facing", "counted_outside"}) {
    for (const char* t : {"4", "8", "32"}) {
      EXPECT_EQ(binHits(ch, "stage1.case_x_tile_size", std::string(c) + "/" + t), 0u) << c << t;
    }
    at16 += binHits(ch, "stage1.case_x_tile_size", std::string(c) + "/16");
  }
  EXPECT_GT(at16, 0u);
  EXPECT_EQ(
      binHits(ch, "stage1.depth_bounds", "inside") + binHits(ch, "stage1.depth_bounds", "rejected"),
      0u);
  EXPECT_EQ(binHits(ch, "delay_stream.ring", "full_ring_wait"), 0u);
  ASSERT_EQ(runHsvsim("check --stream " + stream +
                      " --algorithm hdb --set memory_map.delay_stream_bytes=64 --coverage " + hdb)
                .exit_code,
            0);
  const Json cd = Json::parse(slurp(hdb));
  EXPECT_GT(binHits(cd, "stage1.depth_bounds", "inside"), 0u);
  EXPECT_GT(binHits(cd, "delay_stream.ring", "full_ring_wait"), 0u);
  EXPECT_EQ(binHits(cd, "stage2.volume_start_x_algorithm", "classified/h"), 0u);
  EXPECT_GT(binHits(cd, "stage2.volume_start_x_algorithm", "classified/hdb") +
                binHits(cd, "stage2.volume_start_x_algorithm", "overflowed/hdb"),
            0u);
  const CliResult run =
      runHsvsim("run --stream " + stream + " --no-images --out " + (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("Functional coverage: "), std::string::npos) << run.out;
}

// The CI's regression slice (docs/verification.md, "Closure"): the seeds of the baseline
// still hit every bin it hit. The baseline check itself fails when a bin is lost.
TEST(VerifyCli, RegressionSliceKeepsItsCoverage) {
  const fs::path out = scratch("slice");
  const std::string baseline = HSVSIM_SOURCE_DIR "/tests/data/verify/coverage_baseline.json";
  const CliResult r = runHsvsim("verify --seeds 1..300 -j 2 --no-shrink --coverage-baseline " +
                                baseline + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("and is not now"), std::string::npos) << r.out;
  Json lost = Json::parse(slurp(baseline));
  for (Json& p : lost["points"]) {
    for (Json& b : p["bins"]) {
      if (p["name"] == "cache.access" && b["name"] == "z/write_hit") b["hits"] = 1;
    }
  }
  const fs::path edited = scratch("slice_baseline.json");
  std::ofstream(edited) << lost.dump();
  const CliResult bad = runHsvsim("verify --seeds 1..3 --coverage-baseline " + edited.string() +
                                  " --out " + scratch("slice_bad").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.out;
  EXPECT_NE(bad.out.find("coverage: cache.access/z/write_hit was hit in"), std::string::npos)
      << bad.out;
}

// The worked example of docs/verification.md: seed 5's shrunk stream with the boundary bit
// lost. The trace of tile (0, 11) shows Stage 1 finding the boundary and the fault losing it,
// Stage 2 then taking the tile as lit, and the PSV entry's transactions in between.
TEST(VerifyCli, TileTraceShowsThePairsAndTransactionsBehindATile) {
  const fs::path dir = scratch("trace");
  fs::create_directories(dir);
  const std::string stream = (dir / "s.hsvs").string();
  std::ofstream(stream) << "hsvs 1\nframe 5 3 208\n"
                           "occluder 1 2 -1 3 1 -1 0 1 -1 -2 2 3\n"
                           "bsv 1 zpass bounds 0.43428832 0.76588875\n"
                           "sv 7 -2 -0 1 -4 1 0 1 3 -3 -0 1\nesv\nend_frame\n";
  const fs::path csv = dir / "trace.csv";
  const CliResult r =
      runHsvsim("check --stream " + stream + " --algorithm h --inject stage1-loses-boundary" +
                " --trace-tile 0,11 --trace-csv " + csv.string());
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const std::string trace = slurp(csv);
  EXPECT_EQ(trace.rfind("time_ns,unit,socket,command,address,length,traffic_class,latency_ns,"
                        "outcome,volume,triangle,event\n",
                        0),
            0u)
      << trace;
  EXPECT_NE(trace.find(",h.stage1,,pair,,,,,,1,0,boundary (lost: stage1-loses-boundary)"),
            std::string::npos)
      << trace;
  EXPECT_NE(trace.find(",h.stage2,,pair,,,,,,1,0,lit"), std::string::npos) << trace;
  EXPECT_NE(trace.find(",h.stage2,memory,read,"), std::string::npos) << trace;
  EXPECT_NE(trace.find(",h.memory.psv_cache,h.memory.dram,read,"), std::string::npos) << trace;
  // Without the fault, the tile is a boundary tile and goes per pixel.
  ASSERT_EQ(runHsvsim("check --stream " + stream + " --algorithm h --trace-tile 0,11 --trace-csv " +
                      csv.string())
                .exit_code,
            0);
  EXPECT_NE(slurp(csv).find(",h.stage2,,pair,,,,,,1,0,per_pixel_boundary"), std::string::npos);
}

// An address range traces exactly the transactions whose bytes overlap it.
TEST(VerifyCli, AddressTraceKeepsOverlappingTransactionsOnly) {
  const fs::path dir = scratch("trace_address");
  fs::create_directories(dir);
  const std::string stream = (dir / "s.hsvs").string();
  ASSERT_EQ(runHsvsim("stimuli --scene simple --frames 0..0 -o " + stream).exit_code, 0);
  const fs::path csv = dir / "trace.csv";
  ASSERT_EQ(
      runHsvsim("check --stream " + stream + " --algorithm bf --trace-address 0x1000..0x10ff" +
                " --trace-csv " + csv.string())
          .exit_code,
      0);
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 6u) << line;
    const std::uint64_t address = std::stoull(f[4], nullptr, 16), length = std::stoull(f[5]);
    EXPECT_LT(address, 0x1100u) << line;
    EXPECT_GT(address + length, 0x1000u) << line;
    ++rows;
  }
  EXPECT_GT(rows, 0u);
}

TEST(VerifyCli, BadTraceOptionsAreUsageErrors) {
  const fs::path dir = scratch("trace_bad");
  fs::create_directories(dir);
  const std::string stream = (dir / "s.hsvs").string();
  ASSERT_EQ(runHsvsim("stimuli --scene simple --frames 0..0 -o " + stream).exit_code, 0);
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--trace-tile 9999,0 --trace-csv t.csv", "--trace-tile 9999,0: expected X,Y of a tile"},
           {"--trace-tile 1 --trace-csv t.csv", "--trace-tile 1: expected X,Y"},
           {"--trace-tile 1,1", "need --trace-csv FILE with check"},
           {"--trace-address 5..2 --trace-csv t.csv", "--trace-address 5..2: expected A..B"}}) {
    const CliResult r = runHsvsim("check --stream " + stream + " " + args, dir.string());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  }
}

TEST(VerifyCli, AFailingSeedIsReproducedAndShrunk) {
  // --out relative to the directory verify runs in: what it prints holds absolute paths.
  const fs::path out = scratch("shrink"), again = scratch("shrink_again");
  const CliResult r =
      runHsvsim("verify --seeds 1 --inject stage2-skips-tile --out " + out.filename().string(),
                out.parent_path().string());
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  // As printed: a new shell in another directory runs it.
  const std::string reproduce =
      std::string(HSVSIM_BINARY) + " verify --seeds 1 --inject stage2-skips-tile";
  EXPECT_NE(r.out.find("reproduce: " + reproduce + "\n"), std::string::npos) << r.out;
  const fs::path dir = out / "failures" / "seed_1";
  // The printed command gives the same seed, stream for stream.
  const CliResult repeated =
      runShell("cd / && " + reproduce + " --no-shrink --out " + again.string());
  EXPECT_EQ(repeated.exit_code, 1) << repeated.err;
  EXPECT_EQ(slurp(again / "failures" / "seed_1" / "stream.hsvs"), slurp(dir / "stream.hsvs"));
  // Smaller, still failing with the fault, exact without it.
  ASSERT_TRUE(fs::exists(dir / "shrunk.hsvs"));
  EXPECT_LT(svLines(dir / "shrunk.hsvs"), svLines(dir / "stream.hsvs"));
  EXPECT_NE(slurp(dir / "shrunk.txt").find("differs from golden"), std::string::npos);
  const std::string shrunk = commandIn(dir / "shrunk_command.txt", "check");
  EXPECT_EQ(runShell(shrunk).exit_code, 1) << shrunk;
  EXPECT_EQ(runShell(shrunk.substr(0, shrunk.find(" --inject"))).exit_code, 0) << shrunk;
  const Json s = summaryOf(out)["failed"][0]["shrunk"];
  EXPECT_TRUE(s["still_fails"].get<bool>());
  EXPECT_GT(s["runs"].get<int>(), 0);
}

}  // namespace
}  // namespace hsvsim::test
