#include "config/cache_config.h"

namespace hsvsim::config {

std::vector<std::string> validate(const CacheConfig& c, const std::string& prefix) {
  const std::uint64_t set_bytes = std::uint64_t{c.line_bytes} * c.ways;
  const std::uint64_t sets = set_bytes == 0 ? 0 : c.size_bytes / set_bytes;
  if (sets != 0 && c.size_bytes % set_bytes == 0 && (sets & (sets - 1)) == 0) return {};
  return {prefix + ".size_bytes: must be a power-of-two number of sets of ways * line_bytes"};
}

CacheConfig& CacheConfigs::operator[](CacheId id) {
  switch (id) {
    case CacheId::Psv:
      return psv;
    case CacheId::Stencil:
      return stencil;
    case CacheId::Z:
      return z;
  }
  return psv;
}

const CacheConfig& CacheConfigs::operator[](CacheId id) const {
  return const_cast<CacheConfigs&>(*this)[id];
}

}  // namespace hsvsim::config
