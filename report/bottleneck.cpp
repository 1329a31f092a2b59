#include "report/bottleneck.h"

#include <algorithm>
#include <cstdio>

#include "golden/algorithm.h"

namespace hsvsim::report {
namespace {

using testbench::TlmAlgorithmRun;

// Each frame's simulated time, the sum of its passes' as stats.json holds them, so that
// a rerun's frame times read back from its stats.json add up the same way.
std::vector<double> frameTimesNs(const TlmAlgorithmRun& run) {
  std::vector<double> ns(run.frames.size(), 0.0);
  for (const RunStatistic& s : tlmStatistics(run)) {
    if (s.name.rfind("simulated_time.", 0) != 0) continue;
    for (std::size_t f = 0; f < ns.size() && f < s.per_frame.size(); ++f) ns[f] += s.per_frame[f];
  }
  return ns;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

std::string times(double speedup) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3fx", speedup);
  return buf;
}

}  // namespace

std::vector<ResourceSpeedup> speedupsOf(const TlmAlgorithmRun& run,
                                        const std::vector<PerturbedRun>& study) {
  const std::vector<double> base = frameTimesNs(run);
  const std::string key(golden::algorithmKey(run.algorithm));
  std::vector<ResourceSpeedup> out;
  for (const PerturbedRun& p : study) {
    const auto it = p.frame_ns.find(key);
    if (!p.not_measured.empty() || it == p.frame_ns.end() || it->second.size() != base.size()) {
      continue;
    }
    ResourceSpeedup s{&p, {}, 0.0};
    for (std::size_t f = 0; f < base.size(); ++f) {
      s.per_frame.push_back(it->second[f] > 0 ? base[f] / it->second[f] : 1.0);
    }
    const double perturbed = sum(it->second);
    s.total = perturbed > 0 ? sum(base) / perturbed : 1.0;
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const ResourceSpeedup& a, const ResourceSpeedup& b) {
    return a.total > b.total;
  });
  return out;
}

std::vector<RunStatistic> bottleneckStatistics(const TlmAlgorithmRun& run,
                                               const std::vector<PerturbedRun>& study) {
  const std::vector<ResourceSpeedup> speedups = speedupsOf(run, study);
  std::vector<RunStatistic> out;
  for (const PerturbedRun& p : study) {
    const auto it = std::find_if(speedups.begin(), speedups.end(),
                                 [&](const ResourceSpeedup& s) { return s.run == &p; });
    if (it == speedups.end()) continue;
    out.push_back({"bottleneck." + p.resource, "x",
                   "frame time as configured over the frame time with " + p.what +
                       " twice as good (" + p.settings + ")",
                   it->per_frame, it->total});
  }
  return out;
}

PerturbationBound perturbationBound(const std::vector<ResourceSpeedup>& speedups) {
  if (speedups.empty() || speedups.front().total < kSignificantSpeedup) {
    return {"none", "no resource twice as good speeds the frames up by " +
                        times(kSignificantSpeedup) +
                        (speedups.empty() ? ""
                                          : "; the most, " + speedups.front().run->resource + ", " +
                                                times(speedups.front().total))};
  }
  const ResourceSpeedup& top = speedups.front();
  return {top.run->resource, times(top.total) + " faster with " + top.run->what +
                                 " twice as good (" + top.run->settings + ")"};
}

std::string formatBottleneckTable(const testbench::TlmRun& run,
                                  const std::vector<PerturbedRun>& study) {
  // speedup[r][a]: resource r's speedup for algorithm a, 0 when not measured.
  std::vector<std::vector<double>> speedup(study.size(),
                                           std::vector<double>(run.algorithms.size(), 0.0));
  for (std::size_t a = 0; a < run.algorithms.size(); ++a) {
    for (const ResourceSpeedup& s : speedupsOf(run.algorithms[a], study)) {
      speedup[static_cast<std::size_t>(s.run - study.data())][a] = s.total;
    }
  }
  std::vector<std::size_t> order(study.size());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
  const auto largest = [&](std::size_t r) {
    return *std::max_element(speedup[r].begin(), speedup[r].end());
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return largest(x) > largest(y); });

  std::string out =
      "Bottleneck: frame-time speedup with each resource twice as good in turn (--bottleneck)\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-36s", "Resource");
  out += line;
  for (const TlmAlgorithmRun& a : run.algorithms) {
    std::snprintf(line, sizeof line, "%14s",
                  std::string(golden::algorithmLabel(a.algorithm)).c_str());
    out += line;
  }
  out += "\n";
  std::string unmeasured;
  for (std::size_t r : order) {
    const PerturbedRun& p = study[r];
    if (!p.not_measured.empty()) {
      unmeasured += "  " + p.resource + ": " + p.not_measured + "\n";
      continue;
    }
    std::snprintf(line, sizeof line, "%-36s", p.resource.c_str());
    out += line;
    for (double s : speedup[r]) {
      std::snprintf(line, sizeof line, "%14s", s > 0 ? times(s).c_str() : "-");
      out += line;
    }
    out += "   " + p.what + "\n";
  }
  if (!unmeasured.empty()) out += "Not measured:\n" + unmeasured;
  return out;
}

}  // namespace hsvsim::report
