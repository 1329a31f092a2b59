#pragma once
// A cache's configuration (the cache.<id>.* keys of docs/configuration.md): size, line size,
// associativity, timing and policies; the caches of a pipeline, by a typed id. Plain data,
// read by tlm/cache.h's model.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hsvsim::config {

struct CacheConfig {
  std::uint32_t size_bytes = 2048;
  std::uint32_t line_bytes = 64;
  std::uint32_t ways = 4;  // 1: direct-mapped
  std::uint32_t hit_cycles = 1;
  double clock_mhz = 365.0;
  bool write_back = true;  // false: write-through
  bool write_allocate = true;
  // The set index: the line number's low bits, XORed with the tag's low bits when
  // `xor_sets`, so that a buffer whose row pitch is a multiple of a way's size does not map
  // every row of tiles to the same sets (docs/hardware.md, "Caches").
  bool xor_sets = true;
  // Approximately timed only.
  std::uint32_t mshrs = 4;         // misses in flight
  std::uint32_t write_buffer = 4;  // write-backs (and write-through writes) in flight
};

// The largest cache modelled: its data array is allocated whole (docs/limits.md).
inline constexpr std::uint32_t kMaxCacheBytes = 64u << 20;

// The rule between a cache's fields, its size a power-of-two number of sets (each field's
// own range is the parameter table's); the problem names its key under `prefix`.
std::vector<std::string> validate(const CacheConfig& config, const std::string& prefix);

// The caches of a pipeline: the PSV cache of Stage 1 and Stage 2, the Z cache and the
// stencil cache.
enum class CacheId : std::uint8_t { Psv, Stencil, Z };

// Every cache, in the order their rules are checked and reported.
inline constexpr std::array<CacheId, 3> kCacheIds{CacheId::Psv, CacheId::Stencil, CacheId::Z};

// The cache's name in its keys: cache.<name>.size_bytes.
constexpr std::string_view cacheName(CacheId id) {
  switch (id) {
    case CacheId::Psv:
      return "psv";
    case CacheId::Stencil:
      return "stencil";
    case CacheId::Z:
      return "z";
  }
  return "?";
}

// A configuration per cache, by name or by id.
struct CacheConfigs {
  CacheConfig psv, stencil, z;

  CacheConfig& operator[](CacheId id);
  const CacheConfig& operator[](CacheId id) const;
};

}  // namespace hsvsim::config
