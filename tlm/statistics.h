#pragma once
// Statistics of the model's modules, recorded frame by frame (docs/cli.md, "stats.json").
// A module implements StatisticsSource: statistics() gives every entry's name, unit,
// description, kind and its value over the frame in progress; closeFrame() ends that frame.
// The testbench reads every source of a pipeline at each frame's end and then closes the
// frame, so that per-frame values are recorded as they happen, never by subtracting
// snapshots, and a run's value follows from its frames' by the entry's kind.

#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

namespace hsvsim::mem {

enum class StatisticKind : std::uint8_t {
  Sum,       // accrues over the frame; the run's value is the sum of its frames'
  Maximum,   // the most at once within the frame; the run's is the largest frame's
  Constant,  // a property of the design, the same in every frame
};

struct Statistic {
  std::string name;
  std::string unit;
  std::string description;
  double value = 0.0;
  StatisticKind kind = StatisticKind::Sum;
};

// A run's value of a statistic from its frames' values, by its kind; 0 without frames.
double combineFrames(StatisticKind kind, const std::vector<double>& per_frame);

class StatisticsSource {
 public:
  virtual ~StatisticsSource() = default;
  // Every entry, valued over the frame in progress (since construction or closeFrame()).
  virtual std::vector<Statistic> statistics() const = 0;
  // Ends the frame in progress: sums restart from zero, maxima from the present level.
  virtual void closeFrame() = 0;
};

struct SourceStatistics {
  std::string module;  // hierarchical name below the root the sources were found from
  std::vector<Statistic> entries;
};

// Every StatisticsSource at or below `root`, in the object tree's order.
std::vector<StatisticsSource*> statisticsSources(sc_core::sc_object& root);

// The entries of `sources`, each named relative to `root` ("stage2", "memory.dram").
std::vector<SourceStatistics> readStatistics(const sc_core::sc_object& root,
                                             const std::vector<StatisticsSource*>& sources);

}  // namespace hsvsim::mem
