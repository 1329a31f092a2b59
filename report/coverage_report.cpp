#include "report/coverage_report.h"

#include <algorithm>
#include <cstdio>

#include "config/input_error.h"
#include "config/json_document.h"
#include "report/coverage_waivers.h"

namespace hsvsim::report {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "hsvsim-coverage";

std::string percent(std::size_t part, std::size_t whole) {
  char s[16];
  std::snprintf(s, sizeof s, "%.0f%%",
                whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 100.0);
  return s;
}

}  // namespace

Json coverageJson(const CoverageData& points) {
  Json list = Json::array();
  for (const mem::CoveragePoint& p : points) {
    Json bins = Json::array();
    for (const mem::CoverageBin& b : p.bins) {
      Json bin{{"name", b.name}, {"hits", b.hits}};
      if (b.illegal) bin["illegal"] = true;
      if (const std::string why = waiverOf(p.name, b.name); !why.empty()) bin["waived"] = why;
      bins.push_back(bin);
    }
    list.push_back({{"name", p.name}, {"description", p.description}, {"bins", bins}});
  }
  const CoverageSummary s = summarize(points);
  return {{"format", kFormat},
          {"version", 1},
          {"bins", s.bins},
          {"bins_hit", s.hit},
          {"bins_waived", s.waived.size()},
          {"illegal_bins_hit", s.illegal},
          {"points", list}};
}

CoverageData readCoverage(const std::string& path) {
  const Json doc = config::loadJsonFile(path);
  auto fail = [&](const std::string& what) {
    throw config::InputError(path + ": " + what + " (not a coverage file of hsvsim)");
  };
  if (!doc.is_object() || doc.value("format", "") != kFormat || !doc.contains("points") ||
      !doc["points"].is_array()) {
    fail("no \"format\": \"" + std::string(kFormat) + "\" with \"points\"");
  }
  CoverageData points;
  for (const Json& p : doc["points"]) {
    if (!p.is_object() || !p.contains("name") || !p["name"].is_string() || !p.contains("bins") ||
        !p["bins"].is_array()) {
      fail("a point without a name or bins");
    }
    mem::CoveragePoint point{p["name"], p.value("description", ""), {}};
    for (const Json& b : p["bins"]) {
      if (!b.is_object() || !b.contains("name") || !b["name"].is_string() || !b.contains("hits") ||
          !b["hits"].is_number_unsigned()) {
        fail("point " + point.name + ": a bin without a name or a count of hits");
      }
      point.bins.push_back({b["name"], b["hits"].get<std::uint64_t>(), b.value("illegal", false)});
    }
    points.push_back(std::move(point));
  }
  return points;
}

CoverageSummary summarize(const CoverageData& points) {
  CoverageSummary s;
  for (const mem::CoveragePoint& p : points) {
    for (const mem::CoverageBin& b : p.bins) {
      if (b.illegal) {
        if (b.hits > 0) s.illegal.push_back(p.name + "/" + b.name);
        continue;
      }
      if (!waiverOf(p.name, b.name).empty()) {
        s.waived.push_back(p.name + "/" + b.name);
        if (b.hits > 0) s.waived_hit.push_back(p.name + "/" + b.name);
        continue;
      }
      ++s.bins;
      s.hit += b.hits > 0 ? 1 : 0;
    }
  }
  return s;
}

std::string coverageSummaryLine(const CoverageData& points) {
  const CoverageSummary s = summarize(points);
  std::string line = "Functional coverage: " + std::to_string(s.hit) + " of " +
                     std::to_string(s.bins) + " bins hit (" + percent(s.hit, s.bins) + ")";
  if (!s.waived.empty()) line += ", " + std::to_string(s.waived.size()) + " waived as unreachable";
  if (!s.waived_hit.empty()) {
    line += "; WAIVED bins hit (their waivers are wrong):";
    for (const std::string& b : s.waived_hit) line += " " + b;
  }
  if (s.illegal.empty()) return line + ", no illegal bin hit";
  line += "; ILLEGAL bins hit:";
  for (const std::string& b : s.illegal) line += " " + b;
  return line;
}

}  // namespace hsvsim::report
