#pragma once
// Shrinking a failing stimulus (docs/verification.md): the smallest frame, and the fewest
// configuration settings, that still fail. `fails` runs the candidate (a TLM run against
// golden in `hsvsim verify`) and says whether it still fails the same way; each call spends
// one unit of the budget, and shrinking stops when it is spent.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::verify {

class ShrinkBudget {
 public:
  explicit ShrinkBudget(std::size_t runs) : left_(runs) {}
  bool take() {
    if (left_ == 0) return false;
    --left_;
    ++used_;
    return true;
  }
  bool spent() const { return left_ == 0; }
  std::size_t used() const { return used_; }

 private:
  std::size_t left_, used_ = 0;
};

// Drops settings while `fails` still holds (a delta-debugging pass: halves, then quarters,
// down to single entries).
std::vector<std::string> shrinkSettings(
    std::vector<std::string> settings,
    const std::function<bool(const std::vector<std::string>&)>& fails, ShrinkBudget& budget);

// Shrinks `frame` while `fails` still holds: drops volumes, then occluders, then each
// volume's triangles; then rounds each triangle's clip coordinates to whole numbers, or to
// sixteenths, or to 256ths; then halves the frame's width and height. `frame` must fail.
golden::Frame shrinkFrame(golden::Frame frame,
                          const std::function<bool(const golden::Frame&)>& fails,
                          ShrinkBudget& budget);

}  // namespace hsvsim::verify
