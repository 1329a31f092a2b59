#pragma once
// Functional coverage (docs/verification.md, "Coverage"): coverpoints with named bins,
// sampled by the hardware units and the memory system where the event happens (never by
// the golden model), and crosses of two coverpoints' bins. A bin may be illegal: hitting
// it is an error the coverage report names. Points are registered by name in one model per
// process (SystemC allows one simulation per process); the pipelines of a run share them,
// so a point counts over every algorithm. Sampling is one increment.

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace hsvsim::mem {

struct CoverageBin {
  std::string name;
  std::uint64_t hits = 0;
  bool illegal = false;
};

// A point's bins as reported: "stage1.outcome" with its bins, or a cross such as
// "stage1.outcome_x_tile_size" with bins "boundary/4", ...
struct CoveragePoint {
  std::string name;
  std::string description;
  std::vector<CoverageBin> bins;
};

class Coverpoint {
 public:
  Coverpoint(std::string name, std::string description, std::vector<std::string> bins,
             std::vector<std::string> illegal, std::size_t columns);
  void sample(std::size_t bin) { ++hits_[bin]; }
  // A cross's bin: row of the first point's bins, column of the second's.
  void sample(std::size_t row, std::size_t column) { ++hits_[row * columns_ + column]; }

  const std::string& name() const { return name_; }
  CoveragePoint snapshot() const;

 private:
  friend class CoverageModel;
  std::string name_, description_;
  std::vector<std::string> bins_;
  std::vector<bool> illegal_;
  std::vector<std::uint64_t> hits_;
  std::size_t columns_;
};

class CoverageModel {
 public:
  // The point of that name, made on first use; a second registration must name the same
  // bins (a std::logic_error otherwise). `illegal` bins follow the legal ones.
  Coverpoint& point(const std::string& name, const std::string& description,
                    const std::vector<std::string>& bins,
                    const std::vector<std::string>& illegal = {});
  // The cross of two bin lists: bins "a/b" in row-major order.
  Coverpoint& cross(const std::string& name, const std::string& description,
                    const std::vector<std::string>& rows, const std::vector<std::string>& columns);

  // Every point, in the order of registration.
  std::vector<CoveragePoint> snapshot() const;

 private:
  Coverpoint& add(const std::string& name, const std::string& description,
                  std::vector<std::string> bins, const std::vector<std::string>& illegal,
                  std::size_t columns);
  std::deque<Coverpoint> points_;  // stable addresses for the units' references
};

// The process's coverage model.
CoverageModel& coverage();

}  // namespace hsvsim::mem
