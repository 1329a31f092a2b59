#pragma once
// The RTL mutations (docs/rtl.md, "Mutations"): deliberate bugs in a block's source. Each
// block's mutations are compiled into one more Verilation of it, the mutant schema
// (HSVSIM_MUTANTS, rtl/CMakeLists.txt), where its pin mutation_i selects the one that acts.
// `--inject NAME` arms one as it arms a fault of a TLM unit (tlm/fault.h): the pipeline
// then runs the block's mutants in place of its unit, whatever rtl.* says, and verify is to
// catch it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tlm/fault.h"

namespace hsvsim::modules {

// A mutation, with the rtl.* block it lives in and its value of the block's mutation_i (the
// block's source names it). Its FaultInfo's period is 1: the mutated logic acts wherever it
// is reached.
struct RtlMutation {
  mem::FaultInfo info;
  std::string_view block;
  std::uint32_t number;
};

inline constexpr RtlMutation kStage2DecideFlippedComparison{
    {"rtl-stage2-decide-flipped-comparison", 1,
     "rtl/stage2_decide.sv: the PSV stencil's test flipped (a tile in shadow taken for lit, a "
     "lit one for in shadow)"},
    "stage2_decide",
    1};
inline constexpr RtlMutation kStage2DecidePerPixelWhenLit{
    {"rtl-stage2-decide-per-pixel-when-lit", 1,
     "rtl/stage2_decide.sv: a lit tile decided per pixel as well"},
    "stage2_decide",
    2};
inline constexpr RtlMutation kStage2DecideBoundaryFromPsvStencil{
    {"rtl-stage2-decide-boundary-from-psv-stencil", 1,
     "rtl/stage2_decide.sv: a boundary tile in shadow taken from the PSV stencil"},
    "stage2_decide",
    3};
inline constexpr RtlMutation kDelayStreamOffByOneHead{
    {"rtl-delay-stream-off-by-one-head", 1,
     "rtl/delay_stream.sv: the ring's head wraps one byte after the ring's end"},
    "delay_stream",
    1};
inline constexpr RtlMutation kDelayStreamStuckWriteValid{
    {"rtl-delay-stream-stuck-write-valid", 1,
     "rtl/delay_stream_writer.sv: the memory write channel's valid stays up a cycle after an "
     "entry's last beat"},
    "delay_stream",
    2};
inline constexpr RtlMutation kDelayStreamOverrunsByABeat{
    {"rtl-delay-stream-overruns-by-a-beat", 1,
     "rtl/delay_stream_writer.sv: an entry fits a ring with 16 bytes fewer free than it needs"},
    "delay_stream",
    3};
inline constexpr RtlMutation kDelayStreamFreesABeatTooMany{
    {"rtl-delay-stream-frees-a-beat-too-many", 1,
     "rtl/delay_stream.sv: a read frees 16 bytes more than its entry"},
    "delay_stream",
    4};
inline constexpr RtlMutation kDelayStreamCountsWritesTwice{
    {"rtl-delay-stream-counts-writes-twice", 1,
     "rtl/delay_stream.sv: the bytes an entry's last beat writes counted twice"},
    "delay_stream",
    5};
inline constexpr RtlMutation kPsvPoolHighestFreeBuffer{
    {"rtl-psv-pool-highest-free-buffer", 1,
     "rtl/psv_pool.sv: a lock takes the highest-numbered free buffer, not the lowest (the "
     "images stay right: only the twin check sees it)"},
    "psv_pool",
    1};
inline constexpr RtlMutation kPsvPoolStage2IgnoresStage1Holds{
    {"rtl-psv-pool-stage2-ignores-stage1-holds", 1,
     "rtl/psv_pool.sv: Stage 2's hold table sees none of Stage 1's held lines"},
    "psv_pool",
    2};

// The mutations no pipeline reaches, for the pin-level benches of tests/rtl/: the
// transactors take every answer at once, so a block that moves on without its ready
// behaves as designed there.
inline constexpr std::uint32_t kStage2DecideIgnoresReady = 4;
inline constexpr std::uint32_t kDelayStreamIgnoresReady = 6;

const std::vector<const RtlMutation*>& rtlMutations();

// The mutation armed as `fault`, or null (no fault, or a TLM unit's).
const RtlMutation* armedMutation(mem::ArmedFault fault);

// The value of `block`'s mutation_i for `fault`: its mutation's number, 0 for none.
std::uint32_t mutationOf(mem::ArmedFault fault, std::string_view block);

// Whether `fault` is a mutation of `block` (an rtl.* name).
bool mutates(mem::ArmedFault fault, std::string_view block);

// One line a mutation, `hsvsim verify --list-mutations`: its name and what it breaks.
std::string formatMutationTable();

}  // namespace hsvsim::modules
