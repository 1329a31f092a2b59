#pragma once
// The pool of PSV buffers in memory (paper Section 5), a small target on the data path
// (docs/hardware.md, "Control targets"): Stage 1 reads its `lock` register at a volume's
// BSV and the response, the index of a free buffer, comes once one is free; Stage 2 writes
// a buffer's index to its `release` register after the volume's ESV. With it, the line
// interlock of the two stages' PSV line registers (psv_line_buffer.h): a stage holds the
// line it has loaded until it has written it back, and the other waits for that line. The
// interlock compares two registers, as wires would, so it is a call, not a transaction.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <systemc>

#include "modules/psv_line_buffer.h"
#include "tlm/fault.h"
#include "tlm/queued_target.h"
#include "tlm/statistics.h"

namespace hsvsim::modules {

// The PSV pool's deliberate bug (tlm/fault.h).
inline constexpr mem::FaultInfo kPsvPoolReleasesEarly{
    "psv-pool-releases-early", 2,
    "the PSV pool puts a buffer back on its free list as soon as Stage 1 locks it"};

class PsvPool : public sc_core::sc_module, public mem::StatisticsSource {
 public:
  // READ of 4 bytes (little-endian buffer index) on `lock`, WRITE of one on `release`.
  static constexpr std::uint64_t kLockRegister = 0x0;
  static constexpr std::uint64_t kReleaseRegister = 0x0;

  mem::QueuedTarget lock;     // Stage 1
  mem::QueuedTarget release;  // Stage 2

  // `fault`: the run's armed fault (tlm/fault.h); the pool's is kPsvPoolReleasesEarly (above).
  PsvPool(const sc_core::sc_module_name& name, std::uint32_t buffers, config::TimingMode mode,
          mem::ArmedFault fault = nullptr);

  // The line interlock; stage is 0 (Stage 1) or 1 (Stage 2). A stage may hold several
  // lines (Stage 1's read-ahead), each until its write-back.
  enum Stage : std::size_t { kStage1 = 0, kStage2 = 1 };
  bool lineFree(std::uint64_t line, Stage stage) const {
    const std::vector<std::uint64_t>& other = held_[1 - stage];
    return std::find(other.begin(), other.end(), line) == other.end();
  }
  void holdLine(std::uint64_t line, Stage stage);
  void releaseLine(std::uint64_t line, Stage stage);
  const sc_core::sc_event& lineReleased() const { return line_released_; }

  std::uint32_t locked() const { return locked_; }
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  // Answers every release, then every lock a free buffer can serve.
  void serve();
  std::uint32_t takeLowestFree();

  std::uint32_t buffers_;
  std::vector<std::uint32_t> free_;  // lowest index on top
  bool lock_waiting_ = false;        // the oldest lock request found no free buffer
  sc_core::sc_event line_released_;
  std::array<std::vector<std::uint64_t>, 2> held_;  // per stage, the lines it holds
  std::uint64_t locks_ = 0, stalls_ = 0;
  std::uint32_t max_locked_ = 0, locked_ = 0;
  mem::FaultTrigger early_release_;
  std::vector<std::uint32_t> released_early_;  // by the fault; their own release is ignored
};

// Makes `buffer`, `stage`'s line register, take part in the pool's line interlock;
// stall(event, reason, ready) waits as the stage's unit waits (Unit::stallUntil).
template <typename Stall>
void attachLineInterlock(PsvLineBuffer& buffer, PsvPool& pool, PsvPool::Stage stage, Stall stall) {
  buffer.setInterlock(
      [&pool, stage, stall](std::uint64_t line) {
        stall(pool.lineReleased(), "a PSV line the other stage holds",
              [&] { return pool.lineFree(line, stage); });
        pool.holdLine(line, stage);
      },
      [&pool, stage](std::uint64_t line) { pool.releaseLine(line, stage); });
}

}  // namespace hsvsim::modules
