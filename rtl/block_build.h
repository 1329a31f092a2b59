#pragma once
// Which Verilation of a block a transactor runs (rtl/CMakeLists.txt; docs/rtl.md, "Builds"):
// the block as designed; with Verilator's line and toggle coverage, when the run measures
// it (--rtl-coverage); or its mutant schema with one mutation acting, when that mutation is
// armed (modules/rtl_mutations.h).

#include <cstdint>
#include <memory>
#include <string_view>

#include <systemc>

#include "modules/rtl_mutations.h"
#include "tlm/fault.h"

namespace hsvsim::rtl {

struct BlockBuild {
  enum class Kind { kDesign, kCoverage, kMutants };
  Kind kind = Kind::kDesign;
  std::uint32_t mutation = 0;  // kMutants: the value of the block's mutation_i
};

// The build of `block` (an rtl.* name): its mutants when `fault` is one of its mutations,
// else with coverage when `code_coverage`.
inline BlockBuild blockBuild(mem::ArmedFault fault, bool code_coverage, std::string_view block) {
  if (const std::uint32_t m = modules::mutationOf(fault, block)) {
    return {BlockBuild::Kind::kMutants, m};
  }
  return {code_coverage ? BlockBuild::Kind::kCoverage : BlockBuild::Kind::kDesign, 0};
}

// The Verilated model `build` names, as the transactor's child "block", its pins bound by
// `bind` (which takes the model's unique_ptr and returns it as a module). The mutants'
// mutation_i is bound to `mutation`, which holds the build's choice.
template <class Design, class Coverage, class Mutants, class Bind>
std::unique_ptr<sc_core::sc_module> makeBuild(const BlockBuild& build,
                                              sc_core::sc_signal<std::uint32_t>& mutation,
                                              Bind&& bind) {
  switch (build.kind) {
    case BlockBuild::Kind::kMutants: {
      auto block = std::make_unique<Mutants>("block");
      block->mutation_i(mutation);
      mutation.write(build.mutation);
      return bind(std::move(block));
    }
    case BlockBuild::Kind::kCoverage:
      return bind(std::make_unique<Coverage>("block"));
    case BlockBuild::Kind::kDesign:
      break;
  }
  return bind(std::make_unique<Design>("block"));
}

}  // namespace hsvsim::rtl
