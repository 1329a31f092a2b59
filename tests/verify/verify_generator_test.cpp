// What `hsvsim verify` is built from, without running the model: the weights by name
// (verify/verify_weights.h), the seeds' cases (verify/verify_case.h) and the shrinker
// (verify/frame_shrinker.h) on predicates whose smallest failing input is known.

#include <algorithm>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "config/run_configuration.h"
#include "verify/frame_shrinker.h"
#include "verify/verify_case.h"
#include "verify/verify_weights.h"

namespace hsvsim::verify {
namespace {

TEST(VerifyWeights, EveryWeightIsSetByItsNameAndListed) {
  const std::string list = formatWeights(VerifyWeights{});
  for (const WeightField& f : weightFields()) {
    VerifyWeights w;
    setWeight(w, f.name + "=0.25");
    EXPECT_EQ(f.value(w), 0.25) << f.name;
    EXPECT_NE(list.find(f.name), std::string::npos) << f.name;
  }
  VerifyWeights w;
  setWeight(w, "stimulus.prism=7");
  EXPECT_EQ(w.stimulus.prism, 7.0) << "a relative weight may exceed 1";
}

TEST(VerifyWeights, BadAssignmentsNameTheWeight) {
  VerifyWeights w;
  for (const char* bad :
       {"stimulus.zpass=1.5", "stimulus.zpass=-0.1", "stimulus.zpass=x", "stimulus.zpass=0.5x",
        "stimulus.prism=-1", "stimulus.prism=nan", "stimulus.zpass", "configuration.at=inf"}) {
    try {
      setWeight(w, bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string name = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find("--weight " + name), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(setWeight(w, "no.such=1"), std::invalid_argument);
}

TEST(VerifyCase, TheSeedFixesFrameAndSettings) {
  const VerifyWeights w;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const VerifyCase a = makeVerifyCase(seed, w), b = makeVerifyCase(seed, w);
    EXPECT_EQ(a.settings, b.settings);
    EXPECT_EQ(a.frame.width, b.frame.width);
    EXPECT_EQ(a.frame.volumes.size(), b.frame.volumes.size());
    EXPECT_EQ(a.frame.index, seed);
  }
}

// Every seed's settings form a valid configuration, and over a regression they reach every
// tile size, both timing modes and the degraded memory configurations.
TEST(VerifyCase, SettingsAreValidAndCoverTheConfigurationSpace) {
  const VerifyWeights w;
  std::set<std::uint32_t> tiles;
  std::set<config::TimingMode> timings;
  std::set<std::string> keys;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const VerifyCase c = makeVerifyCase(seed, w);
    config::PipelineConfig config;
    ASSERT_NO_THROW(config = config::loadConfiguration(std::string(), c.settings))
        << "seed " << seed;
    tiles.insert(config.frame.tile_size);
    timings.insert(config.pipeline.timing);
    for (const std::string& s : c.settings) keys.insert(s.substr(0, s.find('=')));
    EXPECT_GE(c.frame.width, 8u);
    EXPECT_LE(c.frame.width, 512u);
  }
  EXPECT_EQ(tiles, (std::set<std::uint32_t>{4, 8, 16, 32}));
  EXPECT_EQ(timings, (std::set<config::TimingMode>{config::TimingMode::LooselyTimed,
                                                   config::TimingMode::ApproximatelyTimed}));
  for (const char* key :
       {"memory_map.delay_stream_bytes", "memory_map.psv_buffers", "cache.psv.size_bytes",
        "stage2.smin_smax_bits", "stage1.shared_sample", "stage1.clear_block_pixels",
        "pipeline.fifo_depth", "stage2.tiles_per_clock", "dram.preset", "dram.scheduler"}) {
    EXPECT_TRUE(keys.count(key)) << key;
  }
}

TEST(VerifyCase, ConfigurationWeightsAtZeroLeaveTheDefaults) {
  VerifyWeights w;
  w.configuration = ConfigWeights{};
  for (const WeightField& f : weightFields()) {
    if (f.name.rfind("configuration.", 0) == 0) f.value(w) = 0.0;
  }
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    EXPECT_TRUE(makeVerifyCase(seed, w).settings.empty()) << seed;
  }
}

// A frame of four volumes of three triangles each (ids 0..3) and two occluders.
golden::Frame frameToShrink() {
  golden::Frame f;
  f.width = 64;
  f.height = 48;
  for (std::uint32_t v = 0; v < 4; ++v) {
    golden::ShadowVolume volume;
    volume.id = v;
    for (int t = 0; t < 3; ++t) {
      const float x = 0.1f * static_cast<float>(v) + 0.05f * static_cast<float>(t);
      volume.triangles.push_back({{glm::vec4(x, 0.3f, 0.2f, 1.0f), glm::vec4(0.7f, x, 0.2f, 1.0f),
                                   glm::vec4(0.1f, 0.9f, 0.2f, 1.3f)}});
    }
    f.volumes.push_back(volume);
  }
  f.occluders = f.volumes[0].triangles;
  f.occluders.resize(2);
  return f;
}

// Fails while volume 2 keeps its second triangle and the frame is at least 10 pixels wide.
bool failsOnVolume2Triangle1(const golden::Frame& f, const golden::ClipTriangle& culprit) {
  if (f.width < 10) return false;
  for (const auto& v : f.volumes) {
    if (v.id != 2) continue;
    for (const auto& t : v.triangles) {
      if (std::fabs(t.v[0].x - culprit.v[0].x) < 0.02f) return true;
    }
  }
  return false;
}

TEST(FrameShrinker, KeepsOnlyWhatTheFailureNeeds) {
  const golden::Frame frame = frameToShrink();
  const golden::ClipTriangle culprit = frame.volumes[2].triangles[1];
  ShrinkBudget budget(1000);
  std::size_t calls = 0;
  const golden::Frame shrunk = shrinkFrame(
      frame,
      [&](const golden::Frame& f) {
        ++calls;
        return failsOnVolume2Triangle1(f, culprit);
      },
      budget);
  ASSERT_EQ(shrunk.volumes.size(), 1u);
  EXPECT_EQ(shrunk.volumes[0].id, 2u);
  ASSERT_EQ(shrunk.volumes[0].triangles.size(), 1u);
  EXPECT_TRUE(shrunk.occluders.empty());
  EXPECT_TRUE(failsOnVolume2Triangle1(shrunk, culprit));
  // Rounded to sixteenths (whole numbers lose the culprit), and halved down to 16 pixels.
  for (const auto& p : shrunk.volumes[0].triangles[0].v) {
    for (int i = 0; i < 4; ++i) EXPECT_EQ(p[i] * 16.0f, std::round(p[i] * 16.0f));
  }
  EXPECT_EQ(shrunk.width, 16u);
  EXPECT_EQ(shrunk.height, 1u);
  EXPECT_EQ(budget.used(), calls);
}

TEST(FrameShrinker, StopsWhenTheBudgetIsSpent) {
  const golden::Frame frame = frameToShrink();
  ShrinkBudget budget(3);
  std::size_t calls = 0;
  const golden::Frame shrunk = shrinkFrame(
      frame,
      [&](const golden::Frame&) {
        ++calls;
        return false;
      },
      budget);
  EXPECT_EQ(calls, 3u);
  EXPECT_TRUE(budget.spent());
  EXPECT_EQ(shrunk.volumes.size(), frame.volumes.size()) << "nothing failed: nothing dropped";
}

TEST(FrameShrinker, SettingsDropToThoseTheFailureNeeds) {
  ShrinkBudget budget(100);
  const std::vector<std::string> settings{"a=1", "b=2", "c=3", "d=4", "e=5"};
  const auto shrunk = shrinkSettings(
      settings,
      [](const std::vector<std::string>& s) {
        return std::count(s.begin(), s.end(), "b=2") && std::count(s.begin(), s.end(), "e=5");
      },
      budget);
  EXPECT_EQ(shrunk, (std::vector<std::string>{"b=2", "e=5"}));
}

}  // namespace
}  // namespace hsvsim::verify
