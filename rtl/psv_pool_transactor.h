#pragma once
// The PSV-buffer pool as RTL (rtl/psv_pool.sv, Verilated) behind the TLM pool's interface
// (modules/psv_buffer_pool.h), for rtl.psv_pool (docs/rtl.md). The transactor turns each
// lock and release transaction, and each stage's hold and release of a PSV line, into a
// valid/ready transfer on the block's pins at the pipeline's clock, and the transfer back
// into the transaction's response; the block's statistics and coverage come from its pins.
// A failed assertion in the block stops the run with the block, the time and its message.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "config/pipeline_config.h"
#include "modules/psv_buffer_pool.h"
#include "modules/psv_free_list.h"
#include "rtl/block_build.h"
#include "rtl/gated_clock.h"
#include "tlm/fault.h"

namespace hsvsim::rtl {

class PsvPoolTransactor : public modules::PsvBufferPool {
 public:
  // The block's capacity as rtl/CMakeLists.txt builds it.
  static constexpr std::uint32_t kMaxBuffers = 16;
  static constexpr std::uint32_t kHoldEntries = 8;

  // Throws config::ConfigError when the configuration needs more than the block holds.
  // `fault`: the run's armed fault, on the block's pins, or one of its mutations (its
  // mutants run); `code_coverage`: run the block Verilated with coverage (rtl/block_build.h).
  PsvPoolTransactor(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
                    mem::ArmedFault fault = nullptr, bool code_coverage = false);
  ~PsvPoolTransactor() override;

  void holdLines(std::uint64_t first, std::uint64_t last, Stage stage,
                 const modules::StageWaits& waits) override;
  void releaseLines(std::uint64_t first, std::uint64_t last, Stage stage) override;
  std::uint32_t locked() const override { return locked_count_.read(); }
  void traceSignals(sc_core::sc_trace_file* file, const std::string& scope) const override;
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  // A request on the pins until its transfer.
  struct Presented {
    bool valid = false;
    bool fault = false;    // lock: the psv-pool-releases-early fault fires on it
    bool stalled = false;  // lock: a cycle passed without a free buffer
  };
  struct StagePins {
    sc_core::sc_signal<bool> hold_valid, hold_ready, drop_valid;
    sc_core::sc_signal<std::uint32_t> hold_first, hold_last, drop_first, held;
    std::optional<std::pair<std::uint32_t, std::uint32_t>> hold;  // lines waiting to be held
    std::deque<std::uint32_t> drops;  // first lines of the ranges to let go, in order
    sc_core::sc_event granted;
    std::uint64_t holds = 0;  // this frame's, with the time they waited for their grant
    sc_core::sc_time hold_wait;
    bool waited = false;  // the hold on the pins saw an edge without its ready
    explicit StagePins(const std::string& prefix);
  };

  void run();
  bool hasWork() const;
  // Samples rtl/pin_coverage.h's pool points on the pins of the coming rising edge.
  void coverPins();
  // Drives the requests onto the pins at a falling edge; true when a pin changed.
  bool driveInputs();
  // Just before a rising edge: whether a transfer happens at it.
  bool transferDue() const;
  // Whether a request came after the last falling edge and is not on the pins yet.
  bool undriven() const;
  void noteStalledLock();
  // A lock on the pins against the TLM twin's free list (modules/twin_disagreement.h).
  void checkLockAgainstTwin();
  void takeTransfers();
  std::uint32_t lineIndex(std::uint64_t line) const;

  std::uint32_t buffers_, line_bytes_;
  mem::FaultTrigger early_release_;
  modules::PsvFreeList twin_;  // the TLM twin's buffers, beside the block
  std::uint64_t twin_locks_ = 0;
  GatedClock clock_;
  sc_core::sc_signal<bool> rst_n_;
  sc_core::sc_signal<std::uint32_t> cfg_buffers_;
  sc_core::sc_signal<bool> lock_valid_, lock_ready_, lock_fault_;
  sc_core::sc_signal<std::uint32_t> lock_buffer_;
  sc_core::sc_signal<bool> release_valid_, release_ready_;
  sc_core::sc_signal<std::uint32_t> release_buffer_;
  sc_core::sc_signal<std::uint32_t> locked_mask_;
  sc_core::sc_signal<std::uint32_t> locked_count_;
  std::array<std::unique_ptr<StagePins>, 2> stages_;
  // The block in the build rtl/block_build.h names, its pins bound to the signals above.
  template <class Block>
  std::unique_ptr<sc_core::sc_module> bindBlock(std::unique_ptr<Block> block);
  BlockBuild block_;
  sc_core::sc_event work_;
  Presented lock_presented_, release_presented_;
  sc_core::sc_time last_rise_;
  bool faulted_lock_ = false;  // the last rise's lock had the fault: a buffer locked for it
  std::uint64_t locks_ = 0, stalls_ = 0;
  std::uint32_t max_locked_ = 0;
};

}  // namespace hsvsim::rtl
