#include "tlm/coverage.h"

#include <stdexcept>

namespace hsvsim::mem {

Coverpoint::Coverpoint(std::string name, std::string description, std::vector<std::string> bins,
                       std::vector<std::string> illegal, std::size_t columns)
    : name_(std::move(name)),
      description_(std::move(description)),
      bins_(std::move(bins)),
      illegal_(bins_.size(), false),
      hits_(bins_.size() + illegal.size(), 0),
      columns_(columns) {
  for (std::string& b : illegal) {
    bins_.push_back(std::move(b));
    illegal_.push_back(true);
  }
}

CoveragePoint Coverpoint::snapshot() const {
  CoveragePoint p{name_, description_, {}};
  for (std::size_t i = 0; i < bins_.size(); ++i)
    p.bins.push_back({bins_[i], hits_[i], illegal_[i]});
  return p;
}

Coverpoint& CoverageModel::add(const std::string& name, const std::string& description,
                               std::vector<std::string> bins,
                               const std::vector<std::string>& illegal, std::size_t columns) {
  for (Coverpoint& p : points_) {
    if (p.name_ != name) continue;
    std::vector<std::string> all = bins;
    all.insert(all.end(), illegal.begin(), illegal.end());
    if (p.bins_ != all)
      throw std::logic_error("coverpoint " + name + " registered with other bins");
    return p;
  }
  return points_.emplace_back(name, description, std::move(bins), illegal, columns);
}

Coverpoint& CoverageModel::point(const std::string& name, const std::string& description,
                                 const std::vector<std::string>& bins,
                                 const std::vector<std::string>& illegal) {
  return add(name, description, bins, illegal, 1);
}

Coverpoint& CoverageModel::cross(const std::string& name, const std::string& description,
                                 const std::vector<std::string>& rows,
                                 const std::vector<std::string>& columns) {
  std::vector<std::string> bins;
  for (const std::string& r : rows) {
    for (const std::string& c : columns) bins.push_back(r + "/" + c);
  }
  return add(name, description, std::move(bins), {}, columns.size());
}

std::vector<CoveragePoint> CoverageModel::snapshot() const {
  std::vector<CoveragePoint> out;
  for (const Coverpoint& p : points_) out.push_back(p.snapshot());
  return out;
}

CoverageModel& coverage() {
  static CoverageModel model;
  return model;
}

}  // namespace hsvsim::mem
