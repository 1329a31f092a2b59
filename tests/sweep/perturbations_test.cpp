// The bottleneck study's resources: each made twice as good from the run's own values, a
// resource at its floor or beyond its key's range not run, with the reason.

#include "sweep/perturbations.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using hsvsim::config::PipelineConfig;
using hsvsim::sweep::Perturbation;
using hsvsim::sweep::perturbationsOf;

Perturbation named(const std::vector<Perturbation>& all, const std::string& resource) {
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const Perturbation& p) { return p.resource == resource; });
  if (it == all.end()) throw std::runtime_error("no resource " + resource);
  return *it;
}

TEST(Perturbations, EachResourceIsTwiceAsGoodAsTheRunsOwnValue) {
  PipelineConfig c;
  c.memory.caches.psv.size_bytes = 1024;
  c.stage2.pixels_per_clock = 12;
  const std::vector<Perturbation> all = perturbationsOf(c);
  EXPECT_EQ(named(all, "psv_cache").settingsText(), "cache.psv.size_bytes=2048");
  EXPECT_EQ(named(all, "stage2_pixel_rate").settingsText(), "stage2.pixels_per_clock=24");
  EXPECT_EQ(named(all, "psv_buffers").settingsText(), "memory_map.psv_buffers=8");
  // Halved timings round up: a timing in cycles is whole; tCWL=1 stays and is not named.
  EXPECT_EQ(named(all, "dram_latency").settingsText(),
            "dram.t.tRCD=3 dram.t.tCL=3 dram.t.tRP=3 dram.t.tRAS=8 dram.t.tWR=2 dram.t.tWTR=1");
  for (const Perturbation& p : all) {
    if (p.resource != "setup_rate") {
      EXPECT_EQ(p.not_applicable, "") << p.resource;
    }
  }
}

TEST(Perturbations, BandwidthDoublesTheClockAndKeepsEveryTimingInNanoseconds) {
  const Perturbation p = named(perturbationsOf(PipelineConfig{}), "dram_bandwidth");
  ASSERT_FALSE(p.settings.empty());
  EXPECT_EQ(p.settings[0].first, "dram.clock_mhz");
  EXPECT_DOUBLE_EQ(p.settings[0].second.get<double>(), 730.0);
  const auto tRCD = std::find_if(p.settings.begin(), p.settings.end(),
                                 [](const auto& s) { return s.first == "dram.t.tRCD"; });
  ASSERT_NE(tRCD, p.settings.end());
  EXPECT_EQ(tRCD->second.get<int>(), 12);
  // tFAW = 0 (disabled) stays disabled: doubled, it is the same, so it is not set.
  EXPECT_EQ(std::count_if(p.settings.begin(), p.settings.end(),
                          [](const auto& s) { return s.first == "dram.t.tFAW"; }),
            0);
}

TEST(Perturbations, AResourceAtItsFloorOrBeyondItsRangeSaysWhy) {
  PipelineConfig c;
  EXPECT_NE(named(perturbationsOf(c), "setup_rate").not_applicable.find("cycles_per_triangle=1"),
            std::string::npos);
  c.setup.cycles_per_triangle = 3;
  EXPECT_EQ(named(perturbationsOf(c), "setup_rate").settingsText(), "setup.cycles_per_triangle=2");

  c.stage1.tiles_per_clock = 4096;
  const Perturbation stage1 = named(perturbationsOf(c), "stage1_rate");
  EXPECT_NE(stage1.not_applicable.find("stage1.tiles_per_clock"), std::string::npos)
      << stage1.not_applicable;

  hsvsim::config::DramTimings& t = c.memory.dram.t;
  t.tRCD = t.tCL = t.tRP = t.tRAS = 1;
  t.tCWL = t.tWR = t.tWTR = 0;
  EXPECT_EQ(named(perturbationsOf(c), "dram_latency").not_applicable,
            "every key of it is at its floor already");
}

}  // namespace
