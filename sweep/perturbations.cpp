#include "sweep/perturbations.h"

#include <cmath>
#include <functional>

#include "config/config_error.h"
#include "config/dotted_key.h"

namespace hsvsim::sweep {
namespace {

using Json = nlohmann::json;

// How a key's value becomes twice as good.
enum class Change { Double, Halve };

struct KeyChange {
  std::string key;
  Change change;
};

struct Resource {
  const char* name;
  const char* what;
  std::vector<KeyChange> keys;
  // When set: why the resource cannot be made twice as good here, empty when it can.
  std::function<std::string(const config::PipelineConfig&)> floor;
};

const char* const kDramTimings[] = {"tRCD", "tCL",  "tCWL", "tRP",   "tRAS", "tWR",
                                    "tWTR", "tRRD", "tFAW", "tREFI", "tRFC"};
const char* const kDramLatencies[] = {"tRCD", "tCL", "tCWL", "tRP", "tRAS", "tWR", "tWTR"};

template <std::size_t N>
std::vector<KeyChange> dramKeys(const char* const (&names)[N], Change change) {
  std::vector<KeyChange> keys;
  for (const char* name : names) keys.push_back({std::string("dram.t.") + name, change});
  return keys;
}

const std::vector<Resource>& resources() {
  static const std::vector<Resource> table = [] {
    // Twice the data rate at the same latency in nanoseconds: the command clock doubles, and
    // every timing in its cycles with it.
    std::vector<KeyChange> bandwidth{{"dram.clock_mhz", Change::Double}};
    for (KeyChange& k : dramKeys(kDramTimings, Change::Double)) bandwidth.push_back(std::move(k));
    return std::vector<Resource>{
        {"dram_bandwidth", "the DRAM's data rate (the same latency in ns)", bandwidth, {}},
        {"dram_latency", "the DRAM's access timings", dramKeys(kDramLatencies, Change::Halve), {}},
        {"setup_rate",
         "triangle set-up",
         {{"setup.cycles_per_triangle", Change::Halve}},
         [](const config::PipelineConfig& c) {
           return c.setup.cycles_per_triangle > 1
                      ? std::string()
                      : "set-up already takes one cycle a triangle (setup.cycles_per_triangle=1)";
         }},
        {"z_rate",
         "the depth pre-pass's pixels per clock",
         {{"z.pixels_per_clock", Change::Double}},
         {}},
        {"stage1_rate",
         "Stage 1's pairs per clock",
         {{"stage1.tiles_per_clock", Change::Double}},
         {}},
        {"stage2_tile_rate",
         "Stage 2's pairs per clock",
         {{"stage2.tiles_per_clock", Change::Double}},
         {}},
        {"stage2_pixel_rate",
         "Stage 2's pixels per clock",
         {{"stage2.pixels_per_clock", Change::Double}},
         {}},
        {"lighting_tile_rate",
         "the lighting pass's tiles per clock",
         {{"lighting.tiles_per_clock", Change::Double}},
         {}},
        {"lighting_pixel_rate",
         "the lighting pass's pixels per clock",
         {{"lighting.pixels_per_clock", Change::Double}},
         {}},
        {"z_cache", "the Z cache's capacity", {{"cache.z.size_bytes", Change::Double}}, {}},
        {"stencil_cache",
         "the stencil cache's capacity",
         {{"cache.stencil.size_bytes", Change::Double}},
         {}},
        {"psv_cache", "the PSV cache's capacity", {{"cache.psv.size_bytes", Change::Double}}, {}},
        {"psv_buffers", "the PSV buffers", {{"memory_map.psv_buffers", Change::Double}}, {}},
        {"delay_stream",
         "the delay stream's ring",
         {{"memory_map.delay_stream_bytes", Change::Double}},
         {}},
        {"requests_in_flight",
         "the requests in flight (units, caches, DRAM queue)",
         {{"z.outstanding", Change::Double},
          {"stage1.outstanding", Change::Double},
          {"stage2.outstanding", Change::Double},
          {"lighting.outstanding", Change::Double},
          {"delay_stream.outstanding", Change::Double},
          {"cache.z.mshrs", Change::Double},
          {"cache.z.write_buffer", Change::Double},
          {"cache.stencil.mshrs", Change::Double},
          {"cache.stencil.write_buffer", Change::Double},
          {"cache.psv.mshrs", Change::Double},
          {"cache.psv.write_buffer", Change::Double},
          {"dram.queue_depth", Change::Double}},
         {}},
    };
  }();
  return table;
}

const Json& valueAt(const Json& document, const std::string& key) {
  std::string pointer = "/" + key;
  for (char& c : pointer) c = c == '.' ? '/' : c;
  return document.at(Json::json_pointer(pointer));
}

// Doubled or halved (rounded up, as a timing in cycles must be whole); integers stay integers.
Json changed(const Json& value, Change change) {
  if (value.is_number_integer()) {
    const auto v = value.get<std::uint64_t>();
    return change == Change::Double ? v * 2 : (v + 1) / 2;
  }
  const double v = value.get<double>();
  return change == Change::Double ? v * 2 : v / 2;
}

}  // namespace

std::string Perturbation::settingsText() const {
  std::string text;
  for (const auto& [key, value] : settings) {
    if (!text.empty()) text += ' ';
    text += key + "=" + value.dump();
  }
  return text;
}

std::vector<Perturbation> perturbationsOf(const config::PipelineConfig& config) {
  const Json base = config::dumpPipelineConfig(config);
  std::vector<Perturbation> out;
  for (const Resource& r : resources()) {
    Perturbation p{r.name, r.what, {}, r.floor ? r.floor(config) : std::string()};
    Json document = base;
    for (const KeyChange& k : r.keys) {
      const Json& before = valueAt(base, k.key);
      const Json after = changed(before, k.change);
      if (after == before) continue;
      p.settings.emplace_back(k.key, after);
      config::writeDottedKey(document, k.key, after);
    }
    if (p.not_applicable.empty() && p.settings.empty()) {
      p.not_applicable = "every key of it is at its floor already";
    }
    if (p.not_applicable.empty()) {
      try {
        config::loadPipelineConfig(document);
      } catch (const config::ConfigError& e) {
        p.not_applicable = e.what();
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace hsvsim::sweep
