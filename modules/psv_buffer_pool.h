#pragma once
// What Stage 1 and Stage 2 see of the pool of PSV buffers (paper Section 5), whichever
// twin runs it: the TLM unit (psv_pool.h) or the RTL (rtl/psv_pool_transactor.h). Two small
// targets on the data path (docs/hardware.md, "Control targets"): Stage 1 reads the `lock`
// register at a volume's BSV and the response, the index of a free buffer, comes once one
// is free; Stage 2 writes a buffer's index to the `release` register after the volume's
// ESV. Beside them, the line interlock of the two stages' PSV line registers
// (psv_line_buffer.h): a stage holds the line it has loaded until it has written it back,
// and the other waits for that line. A hold is a range of lines, as a comparator on line
// addresses would see it: one line, or the lines of a clear block written at once.

#include <cstdint>
#include <functional>
#include <string>

#include <systemc>
#include <tlm>

#include "config/timing_mode.h"
#include "modules/psv_line_buffer.h"
#include "tlm/queued_target.h"
#include "tlm/statistics.h"

namespace hsvsim::modules {

// How a stage's thread waits in the interlock: sync() brings the kernel to the stage's
// time; stall(event, reason, ready) waits for `event` until ready() holds, recorded as a
// stall on `reason` (Unit::stallUntil).
struct StageWaits {
  std::function<void()> sync;
  std::function<void(const sc_core::sc_event&, const std::string&, const std::function<bool()>&)>
      stall;
};

class PsvBufferPool : public sc_core::sc_module, public mem::StatisticsSource {
 public:
  // READ of 4 bytes (little-endian buffer index) on `lock`, WRITE of one on `release`.
  static constexpr std::uint64_t kLockRegister = 0x0;
  static constexpr std::uint64_t kReleaseRegister = 0x0;

  mem::QueuedTarget lock;     // Stage 1
  mem::QueuedTarget release;  // Stage 2

  enum Stage : std::size_t { kStage1 = 0, kStage2 = 1 };
  // The line interlock, on line addresses. A stage may hold several ranges (its read-ahead),
  // each until its write-back, and releases a range whole. holdLines returns once `stage`
  // holds first..last, waiting through `waits` while the other stage holds any of them.
  virtual void holdLines(std::uint64_t first, std::uint64_t last, Stage stage,
                         const StageWaits& waits) = 0;
  virtual void releaseLines(std::uint64_t first, std::uint64_t last, Stage stage) = 0;

  virtual std::uint32_t locked() const = 0;
  // The pins and state registers of an RTL twin, into a wave file (testbench/wave_trace.h).
  virtual void traceSignals(sc_core::sc_trace_file* /*file*/, const std::string& /*scope*/) const {}

 protected:
  PsvBufferPool(const sc_core::sc_module_name& name, config::TimingMode mode);

  // The register's 4 bytes, or false (and an error response) when the request is not one.
  static bool isRegisterAccess(::tlm::tlm_generic_payload& p, bool write, std::uint64_t address);
};

// Makes `buffer`, `stage`'s line register, take part in the pool's line interlock.
void attachLineInterlock(PsvLineBuffer& buffer, PsvBufferPool& pool, PsvBufferPool::Stage stage,
                         StageWaits waits);

}  // namespace hsvsim::modules
