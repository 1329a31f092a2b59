#include "report/coverage_waivers.h"

namespace hsvsim::report {
namespace {

struct Waiver {
  const char* point;
  const char* bin;
  const char* reason;
};

const Waiver kWaivers[] = {
    {"cache.access", "z/write_hit",
     "unreachable: the Z unit writes each depth tile once a frame, whole lines into a cache "
     "emptied at the end of every frame, and nothing else writes depth"},
};

}  // namespace

std::string waiverOf(const std::string& point, const std::string& bin) {
  for (const Waiver& w : kWaivers) {
    if (point == w.point && bin == w.bin) return w.reason;
  }
  return {};
}

}  // namespace hsvsim::report
