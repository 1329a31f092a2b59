#pragma once
// The RTL blocks' part of the functional coverage model (docs/rtl.md, "Coverage"): points
// the transactors sample on the blocks' pins, at the rising edge a transfer or a wait is
// seen, merged into --coverage with the TLM units' points (modules/unit_coverage.h).

#include <cstddef>

#include "tlm/coverage.h"

namespace hsvsim::rtl {

// rtl.psv_pool.lock: each lock transfer. Bins are not exclusive: a lock at once or after a
// wait, and also "with a release" when a release transfers at the same edge.
enum PoolLockBin : std::size_t { kLockAtOnce, kLockAfterWaiting, kLockWithReleaseAtItsEdge };
// rtl.psv_pool.hold: each hold transfer by stage, and each edge at which both stages ask for
// a common line: Stage 2 wins it, or waits for a line Stage 1 held before; never both.
enum PoolHoldBin : std::size_t {
  kHoldStage1AtOnce,
  kHoldStage1AfterWaiting,
  kHoldStage2AtOnce,
  kHoldStage2AfterWaiting,
  kHoldTieWonByStage2,
  kHoldTieWhileStage2Waits,
  kHoldTieGrantedToBoth,  // illegal
};
// rtl.delay_stream.entry: each entry the writer reports done, by what it wrote.
enum StreamEntryBin : std::size_t {
  kEntryTriangle0Hits,  // and 1, 2, 3 hits at kEntryTriangle0Hits + hits
  kEntryRenderState = 4,
  kEntryRepeatedRenderState,
  kEntryFrameBegin,
};
// rtl.delay_stream.channel: edges at which a channel waits or a piece meets the ring's end.
enum StreamChannelBin : std::size_t {
  kChannelEntryWaitsForSpace,
  kChannelWriteBeatWaitsForMemory,
  kChannelWritePieceEndsAtRingEnd,
  kChannelReadWaitsForWrittenBytes,
  kChannelReadPieceEndsAtRingEnd,
  kChannelReaderHistoryReset,
  kChannelErrorResponse,  // illegal: the ring held bytes that are no entry
};

struct RtlPinCoverage {
  mem::Coverpoint& pool_lock;
  mem::Coverpoint& pool_hold;
  mem::Coverpoint& decision_path;    // path (modules::Stage2Path) x 8bit, 1bit
  mem::Coverpoint& decision_minmax;  // equal, spread x 8bit, 1bit
  mem::Coverpoint& stream_entry;
  mem::Coverpoint& stream_channel;
};

// Every point, registered on first use: a transactor calls it as it is built, so a run with
// any RTL block reports every RTL point.
const RtlPinCoverage& rtlPinCoverage();

}  // namespace hsvsim::rtl
