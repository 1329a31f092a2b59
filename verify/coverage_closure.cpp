#include "verify/coverage_closure.h"

#include <algorithm>
#include <cstdio>

#include "report/coverage_waivers.h"

namespace hsvsim::verify {
namespace {

mem::CoveragePoint* findPoint(CoverageData& points, const std::string& name) {
  const auto it = std::find_if(points.begin(), points.end(),
                               [&](const mem::CoveragePoint& p) { return p.name == name; });
  return it == points.end() ? nullptr : &*it;
}

const mem::CoverageBin* findBin(const mem::CoveragePoint& p, const std::string& name) {
  const auto it = std::find_if(p.bins.begin(), p.bins.end(),
                               [&](const mem::CoverageBin& b) { return b.name == name; });
  return it == p.bins.end() ? nullptr : &*it;
}

}  // namespace

void mergeCoverage(CoverageData& into, const CoverageData& from) {
  for (const mem::CoveragePoint& p : from) {
    mem::CoveragePoint* target = findPoint(into, p.name);
    if (!target) {
      into.push_back(p);
      continue;
    }
    for (const mem::CoverageBin& b : p.bins) {
      const auto it = std::find_if(target->bins.begin(), target->bins.end(),
                                   [&](const mem::CoverageBin& t) { return t.name == b.name; });
      if (it == target->bins.end()) {
        target->bins.push_back(b);
      } else {
        it->hits += b.hits;
      }
    }
  }
}

std::string formatCoverageTable(const CoverageData& points) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-36s %9s  %s\n", "point", "bins hit", "bins not hit");
  out += line;
  for (const mem::CoveragePoint& p : points) {
    std::size_t legal = 0, hit = 0;
    std::string empty, waived;
    for (const mem::CoverageBin& b : p.bins) {
      if (b.illegal) {
        if (b.hits > 0) empty += (empty.empty() ? "" : ", ") + b.name + " (ILLEGAL, hit)";
        continue;
      }
      if (const std::string why = report::waiverOf(p.name, b.name); !why.empty()) {
        waived += "; " + b.name + (b.hits > 0 ? " (WAIVED but hit: " : " (waived, ") + why + ")";
        continue;
      }
      ++legal;
      if (b.hits > 0) {
        ++hit;
      } else {
        empty += (empty.empty() ? "" : ", ") + b.name;
      }
    }
    std::snprintf(line, sizeof line, "%-36s %4zu/%-4zu  ", p.name.c_str(), hit, legal);
    out += line + empty + waived + "\n";
  }
  return out;
}

std::vector<std::string> binsLost(const CoverageData& baseline, const CoverageData& now) {
  std::vector<std::string> lost;
  CoverageData current = now;
  for (const mem::CoveragePoint& p : baseline) {
    const mem::CoveragePoint* q = findPoint(current, p.name);
    for (const mem::CoverageBin& b : p.bins) {
      if (b.illegal || b.hits == 0) continue;
      const mem::CoverageBin* c = q ? findBin(*q, b.name) : nullptr;
      if (!c || c->hits == 0) lost.push_back(p.name + "/" + b.name);
    }
  }
  return lost;
}

}  // namespace hsvsim::verify
