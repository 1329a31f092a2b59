#include "rtl/block_build.h"

#include "modules/rtl_mutations.h"
#include "rtl/code_coverage_data.h"
#include "rtl/pin_coverage.h"
#include "rtl/verilator_messages.h"

namespace hsvsim::rtl {

BlockBuild::BlockBuild(mem::ArmedFault fault, bool code_coverage, std::string_view block) {
  catchVerilatorErrors();
  rtlPinCoverage();
  if (const std::uint32_t m = modules::mutationOf(fault, block)) {
    kind_ = Kind::kMutants;
    mutation_.write(m);
  } else if (code_coverage) {
    kind_ = Kind::kCoverage;
  }
}

void BlockBuild::startCoverage() const {
  if (kind_ == Kind::kCoverage) restartCodeCoverage();
}

}  // namespace hsvsim::rtl
