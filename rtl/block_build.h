#pragma once
// A transactor's Verilated block in the build it runs (rtl/CMakeLists.txt; docs/rtl.md,
// "Builds"): the block as designed; with Verilator's line and toggle coverage, when the run
// measures it (--rtl-coverage); or its mutant schema with one mutation acting, when that
// mutation is armed (modules/rtl_mutations.h).

#include <cstdint>
#include <memory>
#include <string_view>

#include <systemc>

#include "tlm/fault.h"

namespace hsvsim::rtl {

class BlockBuild {
 public:
  enum class Kind { kDesign, kCoverage, kMutants };

  // The build of `block` (an rtl.* name): its mutants when `fault` is one of its mutations,
  // else with coverage when `code_coverage`. Also routes Verilator's errors
  // (rtl/verilator_messages.h) and registers the RTL coverpoints (rtl/pin_coverage.h), which
  // every block needs before it runs. Construct it in the transactor's construction.
  BlockBuild(mem::ArmedFault fault, bool code_coverage, std::string_view block);

  // Makes the Verilated model of the build, the transactor's child "block", its pins bound
  // by `bind` (which takes the model's unique_ptr and returns it as a module); the mutants'
  // mutation_i is bound to a signal holding the build's mutation.
  template <class Design, class Coverage, class Mutants, class Bind>
  void make(Bind&& bind) {
    switch (kind_) {
      case Kind::kMutants: {
        auto model = std::make_unique<Mutants>("block");
        model->mutation_i(mutation_);
        model_ = bind(std::move(model));
        return;
      }
      case Kind::kCoverage:
        model_ = bind(std::make_unique<Coverage>("block"));
        return;
      case Kind::kDesign:
        break;
    }
    model_ = bind(std::make_unique<Design>("block"));
  }

  // Called by the transactor's thread at time 0, before its block's reset: zeroes the
  // coverage counts when this is the coverage build (rtl/code_coverage_data.h).
  void startCoverage() const;

 private:
  Kind kind_ = Kind::kDesign;
  sc_core::sc_signal<std::uint32_t> mutation_{"mutation"};  // the mutants' mutation_i
  std::unique_ptr<sc_core::sc_module> model_;
};

}  // namespace hsvsim::rtl
