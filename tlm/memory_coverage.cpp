#include "tlm/memory_coverage.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "config/cache_config.h"

namespace hsvsim::mem {
namespace {

// The rows of cache.access, named as the caches' keys (the modules are <name>_cache).
constexpr std::array<std::string_view, 3> kCaches{config::cacheName(config::CacheId::Psv),
                                                  config::cacheName(config::CacheId::Z),
                                                  config::cacheName(config::CacheId::Stencil)};

}  // namespace

Coverpoint& cacheCoverage() {
  static Coverpoint& p = coverage().cross(
      "cache.access", "each line access of each cache: hit, miss, merged miss, dirty eviction",
      {std::string(kCaches[0]), std::string(kCaches[1]), std::string(kCaches[2])},
      {"read_hit", "read_miss", "write_hit", "write_miss", "merged_miss", "dirty_eviction",
       "request_delayed"});
  return p;
}

std::size_t cacheCoverageRow(const std::string& module_basename) {
  const std::string unit = module_basename.substr(0, module_basename.rfind("_cache"));
  const auto it = std::find(kCaches.begin(), kCaches.end(), unit);
  return it == kCaches.end() ? kNotCovered : static_cast<std::size_t>(it - kCaches.begin());
}

Coverpoint& dramCoverage() {
  static Coverpoint& p = coverage().cross(
      "dram.burst", "each DRAM burst: the state of its bank's row, or a refresh in its way",
      {"row_hit", "row_miss", "row_conflict", "refresh_collision"}, {"read", "write"});
  return p;
}

}  // namespace hsvsim::mem
