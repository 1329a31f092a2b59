#include "verify/verify_case.h"

#include <algorithm>
#include <array>

#include "config/cache_config.h"
#include "stimuli/split_mix.h"

namespace hsvsim::verify {
namespace {

// The configuration of a seed, drawn before its frame (whose tile corners depend on it).
class SettingsDraw {
 public:
  SettingsDraw(stimuli::SplitMix& rng, const ConfigWeights& w) : rng_(rng), w_(w) {}

  void draw(std::vector<std::string>& out) {
    std::uint32_t tile = 8;
    if (rng_.chance(w_.tile_size))
      tile = std::array<std::uint32_t, 3>{4, 16, 32}[rng_.integer(0, 2)];
    if (tile != 8) set(out, "frame.tile_size", tile);
    if (rng_.chance(w_.at)) out.push_back("pipeline.timing=at");
    if (rng_.chance(w_.tiny_delay_stream))
      set(out, "memory_map.delay_stream_bytes", 64 << rng_.integer(0, 3));
    if (rng_.chance(w_.few_psv_buffers)) set(out, "memory_map.psv_buffers", rng_.integer(1, 3));
    if (rng_.chance(w_.tiny_caches)) tinyCaches(out);
    if (rng_.chance(w_.one_bit_smin_smax)) out.push_back("stage2.smin_smax_bits=1");
    const bool shared = rng_.chance(w_.shared_sample);
    if (shared) out.push_back("stage1.shared_sample=true");
    // The clear block holds whole tiles, and a 2x2 group of them when the sample is shared.
    std::uint32_t block = 32;
    const std::uint32_t smallest = std::max<std::uint32_t>(shared ? 2 * tile : tile, 4);
    if (rng_.chance(w_.clear_block)) block = smallest << rng_.integer(0, 3);
    block = std::clamp<std::uint32_t>(std::max(block, smallest), 4, 256);
    if (block != 32) set(out, "stage1.clear_block_pixels", block);
    if (rng_.chance(w_.narrow_units)) narrowUnits(out);
    if (rng_.chance(w_.wide_units)) wideUnits(out);
    if (rng_.chance(w_.dram_preset))
      out.push_back(rng_.chance(0.5) ? "dram.preset=gddr3" : "dram.preset=gddr6");
    if (rng_.chance(w_.fcfs)) out.push_back("dram.scheduler=fcfs");
  }

 private:
  template <typename T>
  static void set(std::vector<std::string>& out, const char* key, T value) {
    out.push_back(std::string(key) + "=" + std::to_string(value));
  }

  void tinyCaches(std::vector<std::string>& out) {
    for (const config::CacheId cache :
         {config::CacheId::Psv, config::CacheId::Z, config::CacheId::Stencil}) {
      const int ways = rng_.integer(1, 2);
      const int sets = rng_.integer(1, 2);
      const std::string prefix = "cache." + std::string(config::cacheName(cache));
      set(out, (prefix + ".ways").c_str(), ways);
      set(out, (prefix + ".size_bytes").c_str(), 64 * ways * sets);
      set(out, (prefix + ".mshrs").c_str(), rng_.integer(1, 2));
      set(out, (prefix + ".write_buffer").c_str(), rng_.integer(1, 2));
    }
  }

  void narrowUnits(std::vector<std::string>& out) {
    for (const char* unit : {"z", "stage1", "stage2", "lighting", "delay_stream"}) {
      set(out, (std::string(unit) + ".outstanding").c_str(), 1);
    }
    out.push_back("stage1.prefetch_lines=0");
    out.push_back("stage2.prefetch_lines=0");
    out.push_back("stage2.prefetch_tiles=1");
    out.push_back("lighting.prefetch_tiles=1");
    out.push_back("pipeline.fifo_depth=1");
  }

  void wideUnits(std::vector<std::string>& out) {
    for (const char* unit : {"stage1", "stage2", "lighting"}) {
      set(out, (std::string(unit) + ".tiles_per_clock").c_str(), rng_.integer(2, 8));
    }
    set(out, "stage2.pixels_per_clock", 16 << rng_.integer(0, 2));
  }

  stimuli::SplitMix& rng_;
  const ConfigWeights& w_;
};

}  // namespace

FittedSettings settingsAlone(std::vector<std::string> drawn) {
  FittedSettings f;
  for (const std::string& s : drawn) {
    if (s.rfind("frame.tile_size=", 0) == 0)
      f.tile_size = static_cast<std::uint32_t>(std::stoul(s.substr(16)));
    if (s == "stage1.shared_sample=true") f.shared_sample = true;
  }
  f.settings = std::move(drawn);
  return f;
}

VerifyCase makeVerifyCase(std::uint64_t seed, const VerifyWeights& weights,
                          const SettingsFit& fit) {
  stimuli::SplitMix rng(seed ^ 0xD1B54A32D192ED03ull);
  VerifyCase c;
  c.seed = seed;
  std::vector<std::string> drawn;
  SettingsDraw(rng, weights.configuration).draw(drawn);
  const FittedSettings fitted = fit(std::move(drawn));
  c.settings = fitted.settings;
  const int largest = rng.chance(weights.large_frame) ? 512 : 160;
  stimuli::RandomFrameOptions o;
  o.seed = rng.next();
  o.width = static_cast<std::uint32_t>(rng.integer(8, largest));
  o.height = static_cast<std::uint32_t>(rng.integer(8, largest));
  o.tile_size = fitted.tile_size;
  o.weights = weights.stimulus;
  if (fitted.shared_sample) o.weights.open = o.weights.wrap = 0.0;
  c.frame = stimuli::makeRandomFrame(o);
  c.frame.index = static_cast<std::uint32_t>(seed & 0xFFFFFFFFu);
  return c;
}

}  // namespace hsvsim::verify
