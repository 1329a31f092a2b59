#pragma once
// The RTL mutations (docs/rtl.md, "Mutations"): deliberate bugs in a block's source, each a
// second Verilation of the block with HSVSIM_MUTATION_<NAME> defined (rtl/CMakeLists.txt).
// `--inject NAME` arms one as it arms a fault of a TLM unit (tlm/fault.h): the pipeline
// then runs the mutated block in place of its unit, whatever rtl.* says, and verify is to
// catch it.

#include <string>
#include <string_view>
#include <vector>

#include "tlm/fault.h"

namespace hsvsim::modules {

// A mutation, with the rtl.* block it lives in. Its FaultInfo's period is 1: the mutated
// logic acts wherever it is reached.
struct RtlMutation {
  mem::FaultInfo info;
  std::string_view block;
};

inline constexpr RtlMutation kStage2DecideFlippedComparison{
    {"rtl-stage2-decide-flipped-comparison", 1,
     "rtl/stage2_decide.sv: the PSV stencil's test flipped (a tile in shadow taken for lit, a "
     "lit one for in shadow)"},
    "stage2_decide"};
inline constexpr RtlMutation kDelayStreamOffByOneHead{
    {"rtl-delay-stream-off-by-one-head", 1,
     "rtl/delay_stream.sv: the ring's head wraps one byte after the ring's end"},
    "delay_stream"};
inline constexpr RtlMutation kDelayStreamStuckWriteValid{
    {"rtl-delay-stream-stuck-write-valid", 1,
     "rtl/delay_stream_writer.sv: the memory write channel's valid stays up a cycle after an "
     "entry's last beat"},
    "delay_stream"};

inline constexpr RtlMutation kPsvPoolHighestFreeBuffer{
    {"rtl-psv-pool-highest-free-buffer", 1,
     "rtl/psv_pool.sv: a lock takes the highest-numbered free buffer, not the lowest (the "
     "images stay right: only the twin check sees it)"},
    "psv_pool"};

const std::vector<const RtlMutation*>& rtlMutations();

// The mutation armed as `fault`, or null (no fault, or a TLM unit's).
const RtlMutation* armedMutation(mem::ArmedFault fault);

// Whether `fault` is a mutation of `block` (an rtl.* name).
bool mutates(mem::ArmedFault fault, std::string_view block);

// One line a mutation, `hsvsim verify --list-mutations`: its name and what it breaks.
std::string formatMutationTable();

}  // namespace hsvsim::modules
