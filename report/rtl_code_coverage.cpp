#include "report/rtl_code_coverage.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "config/input_error.h"
#include "config/input_file.h"

namespace hsvsim::report {
namespace {

constexpr const char* kHeader = "# SystemC::Coverage-3";
// A regression's merged file holds each point once: a few megabytes for every block.
constexpr std::uint64_t kMaxCodeCoverageBytes = 64ull << 20;

// The value of key `key` in a point's name, empty when it has none.
std::string field(const std::string& name, const std::string& key) {
  const std::string marker = "\001" + key + "\002";
  const std::size_t at = name.find(marker);
  if (at == std::string::npos) return {};
  const std::size_t from = at + marker.size();
  return name.substr(from, name.find('\001', from) - from);
}

// The hierarchy from the block's top module on: what follows the component "block", the
// name every transactor gives its Verilated model; a hierarchy without one as it is.
std::string blockHierarchy(const std::string& hier) {
  if (hier.rfind("block.", 0) == 0) return hier.substr(6);
  const std::size_t at = hier.find(".block.");
  return at == std::string::npos ? hier : hier.substr(at + 7);
}

// Two instances' hierarchies as one: their common components, then "*" where they part.
std::string combineHierarchies(const std::string& a, const std::string& b) {
  if (a == b) return a;
  std::size_t common = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size() && a[i] == b[i]; ++i) {
    if (a[i] == '.') common = i + 1;
  }
  return a.substr(0, common) + "*";
}

// The block of a point: the first component of its hierarchy.
std::string blockOf(const std::string& hier) {
  return hier.empty() || hier == "*" ? "other" : hier.substr(0, hier.find('.'));
}

std::string percent(std::size_t part, std::size_t whole) {
  char s[16];
  std::snprintf(s, sizeof s, "%.0f%%",
                whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 100.0);
  return s;
}

std::string baseName(const std::string& path) {
  return path.substr(path.find_last_of('/') + 1);
}

// "sig[3]" as ("sig", 3); a one-bit signal as ("sig", -1).
std::pair<std::string, long> signalBit(const std::string& comment) {
  const std::size_t open = comment.rfind('[');
  if (open == std::string::npos || comment.back() != ']') return {comment, -1};
  return {comment.substr(0, open), std::strtol(comment.c_str() + open + 1, nullptr, 10)};
}

// Each signal with bits that never changed, and those bits as ranges:
// "delay_stream.writer.offset_q[3..5,9]".
std::vector<std::string> untoggledSignals(std::map<std::string, std::vector<long>>&& bits) {
  std::vector<std::string> out;
  for (auto& [signal, list] : bits) {
    std::sort(list.begin(), list.end());
    if (list.size() == 1 && list[0] < 0) {
      out.push_back(signal);
      continue;
    }
    std::string ranges;
    for (std::size_t i = 0; i < list.size();) {
      std::size_t j = i;
      while (j + 1 < list.size() && list[j + 1] == list[j] + 1) ++j;
      ranges += (ranges.empty() ? "" : ",") + std::to_string(list[i]) +
                (j > i ? ".." + std::to_string(list[j]) : "");
      i = j + 1;
    }
    out.push_back(signal + "[" + ranges + "]");
  }
  return out;
}

// Every point line of `text`, in order.
CodeCoverage parseLines(const std::string& text, const std::string& where) {
  CodeCoverage points;
  std::size_t line_number = 0;
  bool header = false;
  for (std::size_t from = 0; from < text.size();) {
    std::size_t end = text.find('\n', from);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(from, end - from);
    from = end + 1;
    ++line_number;
    auto fail = [&](const std::string& what) {
      throw config::InputError(where + ":" + std::to_string(line_number) + ": " + what +
                               " (not a Verilator coverage file)");
    };
    if (!header) {
      if (line.rfind(kHeader, 0) != 0) fail("expected \"" + std::string(kHeader) + "\"");
      header = true;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::size_t close = line.rfind("' ");
    if (line.rfind("C '", 0) != 0 || close == std::string::npos || close < 3) {
      fail("expected a point, C '<name>' <count>");
    }
    const std::string count = line.substr(close + 2);
    if (count.empty() || count.size() > 19 ||
        !std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      fail("the count \"" + count + "\" is not a number below 10^19");
    }
    const std::string full = line.substr(3, close - 3);
    if (full.empty() || full[0] != '\001') fail("a point's name starts with its first key");
    std::string name = full;
    if (const std::size_t at = full.find("\001h\002"); at != std::string::npos) {
      const std::size_t next = full.find('\001', at + 1);
      name = full.substr(0, at) + (next == std::string::npos ? "" : full.substr(next));
    }
    points.push_back({name, blockHierarchy(field(full, "h")), std::stoull(count)});
  }
  if (!header) {
    throw config::InputError(where + ": empty, expected \"" + std::string(kHeader) +
                             "\" (not a Verilator coverage file)");
  }
  return points;
}

}  // namespace

CodeCoverage parseCodeCoverage(const std::string& text, const std::string& where) {
  CodeCoverage summed;
  mergeCodeCoverage(summed, parseLines(text, where));
  return summed;
}

CodeCoverage readCodeCoverage(const std::string& path) {
  return parseCodeCoverage(config::readInputFile(path, kMaxCodeCoverageBytes), path);
}

std::string formatCodeCoverage(const CodeCoverage& points) {
  std::vector<const CodeCoveragePoint*> sorted;
  sorted.reserve(points.size());
  for (const CodeCoveragePoint& p : points) sorted.push_back(&p);
  std::sort(
      sorted.begin(), sorted.end(),
      [](const CodeCoveragePoint* a, const CodeCoveragePoint* b) { return a->name < b->name; });
  std::string out = std::string(kHeader) + "\n";
  for (const CodeCoveragePoint* p : sorted) {
    out += "C '" + p->name + (p->hier.empty() ? "" : "\001h\002" + p->hier) + "' " +
           std::to_string(p->count) + "\n";
  }
  return out;
}

void mergeCodeCoverage(CodeCoverage& into, const CodeCoverage& from) {
  std::unordered_map<std::string, std::size_t> at;
  at.reserve(into.size());
  for (std::size_t i = 0; i < into.size(); ++i) at.emplace(into[i].name, i);
  for (const CodeCoveragePoint& p : from) {
    const auto it = at.find(p.name);
    if (it == at.end()) {
      at.emplace(p.name, into.size());
      into.push_back(p);
    } else {
      CodeCoveragePoint& q = into[it->second];
      q.count += p.count;
      q.hier = combineHierarchies(q.hier, p.hier);
    }
  }
}

std::vector<BlockCodeCoverage> summarizeCodeCoverage(const CodeCoverage& points) {
  struct Missed {
    std::vector<std::pair<std::pair<std::string, long>, std::string>> lines;
    std::map<std::string, std::vector<long>> bits;
  };
  std::map<std::string, BlockCodeCoverage> blocks;
  std::map<std::string, Missed> missed;
  for (const CodeCoveragePoint& p : points) {
    const std::string block = blockOf(p.hier);
    BlockCodeCoverage& b = blocks[block];
    b.block = block;
    const std::string page = field(p.name, "page");
    const std::string comment = field(p.name, "o");
    if (page.rfind("v_toggle/", 0) == 0) {
      ++b.toggles;
      if (p.count > 0) {
        ++b.toggles_hit;
      } else {
        const auto [signal, bit] = signalBit(comment);
        missed[block].bits[p.hier + "." + signal].push_back(bit);
      }
      continue;
    }
    ++b.lines;
    if (p.count > 0) {
      ++b.lines_hit;
    } else {
      const std::string file = baseName(field(p.name, "f"));
      const long line = std::strtol(field(p.name, "l").c_str(), nullptr, 10);
      missed[block].lines.push_back(
          {{file, line}, file + ":" + std::to_string(line) + " (" + comment + ")"});
    }
  }
  std::vector<BlockCodeCoverage> out;
  for (auto& [name, b] : blocks) {
    Missed& m = missed[name];
    std::sort(m.lines.begin(), m.lines.end());
    for (const auto& l : m.lines) {
      if (b.lines_missed.empty() || b.lines_missed.back() != l.second) {
        b.lines_missed.push_back(l.second);
      }
    }
    b.toggles_missed = untoggledSignals(std::move(m.bits));
    out.push_back(std::move(b));
  }
  return out;
}

std::string codeCoverageSummaryLine(const std::vector<BlockCodeCoverage>& blocks) {
  std::string out = "RTL code coverage:";
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const BlockCodeCoverage& b = blocks[i];
    out += std::string(i ? ";" : "") + " " + b.block + " lines " + std::to_string(b.lines_hit) +
           " of " + std::to_string(b.lines) + " (" + percent(b.lines_hit, b.lines) + "), toggles " +
           std::to_string(b.toggles_hit) + " of " + std::to_string(b.toggles) + " (" +
           percent(b.toggles_hit, b.toggles) + ")";
  }
  return blocks.empty() ? out + " no RTL block ran" : out;
}

std::string formatCodeCoverageTable(const std::vector<BlockCodeCoverage>& blocks) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-16s %22s %22s\n", "block", "lines and branches hit",
                "bits that changed");
  out += line;
  for (const BlockCodeCoverage& b : blocks) {
    const std::string lines = std::to_string(b.lines_hit) + " of " + std::to_string(b.lines) +
                              " (" + percent(b.lines_hit, b.lines) + ")";
    const std::string toggles = std::to_string(b.toggles_hit) + " of " + std::to_string(b.toggles) +
                                " (" + percent(b.toggles_hit, b.toggles) + ")";
    std::snprintf(line, sizeof line, "%-16s %22s %22s\n", b.block.c_str(), lines.c_str(),
                  toggles.c_str());
    out += line;
  }
  for (const BlockCodeCoverage& b : blocks) {
    out += "\n" + b.block + ": lines and branches not hit:";
    for (const std::string& l : b.lines_missed) out += "\n  " + l;
    if (b.lines_missed.empty()) out += " none";
    out += "\n" + b.block + ": bits that never changed:";
    for (const std::string& t : b.toggles_missed) out += "\n  " + t;
    if (b.toggles_missed.empty()) out += " none";
    out += "\n";
  }
  return out;
}

}  // namespace hsvsim::report
