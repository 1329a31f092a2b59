#include "golden/counters.h"

namespace hsvsim::golden {

Counters& Counters::operator+=(const Counters& o) {
  Counters& self = *this;
  // Walk both structs in step: the field list lives in forEachCounter only.
  std::uint64_t* fields[64];
  int n = 0;
  forEachCounter(
      self, [&](const char*, CounterUnit, const char*, std::uint64_t& v) { fields[n++] = &v; });
  int i = 0;
  forEachCounter(
      o, [&](const char*, CounterUnit, const char*, const std::uint64_t& v) { *fields[i++] += v; });
  return *this;
}

std::vector<std::string> counterNames() {
  std::vector<std::string> names;
  Counters c;
  forEachCounter(c, [&](const char* name, CounterUnit, const char*, std::uint64_t&) {
    names.emplace_back(name);
  });
  return names;
}

const char* unitName(CounterUnit u) {
  switch (u) {
    case CounterUnit::Count:
      return "count";
    case CounterUnit::Pixels:
      return "pixels";
    case CounterUnit::Accesses:
      return "accesses";
    case CounterUnit::Bytes:
      return "bytes";
    case CounterUnit::Tiles:
      return "tiles";
  }
  return "?";
}

}  // namespace hsvsim::golden
