#include "rtl/psv_pool_transactor.h"

#include <algorithm>
#include <cstring>

#include "Vpsv_pool.h"
#include "Vpsv_pool__coverage.h"
#include "Vpsv_pool__mutants.h"
#include "config/config_error.h"
#include "modules/psv_pool.h"
#include "modules/twin_disagreement.h"
#include "modules/unit_coverage.h"
#include "rtl/pin_coverage.h"
#include "rtl/pin_drive.h"
#include "rtl/verilator_messages.h"

namespace hsvsim::rtl {
namespace {

// The line ranges a stage can hold at once: its read-ahead and the line in use
// (modules/psv_line_buffer.h; a clear block written past the register is one range, held
// alone).
std::uint32_t rangesHeldAtOnce(const config::PipelineConfig& c) {
  return std::max(c.stage1.prefetch_lines, c.stage2.prefetch_lines) + 1;
}

const config::PipelineConfig& checked(const config::PipelineConfig& c) {
  const std::string block = "rtl.psv_pool: ";
  if (c.memory.psv_buffers > PsvPoolTransactor::kMaxBuffers) {
    throw config::ConfigError(
        block + "memory_map.psv_buffers=" + std::to_string(c.memory.psv_buffers) + " exceeds the " +
        std::to_string(PsvPoolTransactor::kMaxBuffers) + " buffers rtl/psv_pool.sv is built with");
  }
  if (rangesHeldAtOnce(c) > PsvPoolTransactor::kHoldEntries) {
    throw config::ConfigError(block + "stage1.prefetch_lines and stage2.prefetch_lines: a stage " +
                              "holds up to " + std::to_string(rangesHeldAtOnce(c)) +
                              " PSV lines at once, more than the " +
                              std::to_string(PsvPoolTransactor::kHoldEntries) +
                              " entries of rtl/psv_pool.sv's hold table");
  }
  if (c.memory.dram.capacity_bytes / c.psvLineBytes() > std::uint64_t{0xffffffff}) {
    throw config::ConfigError(block + "dram.capacity_bytes has more PSV lines than 32 bits count");
  }
  return c;
}

}  // namespace

PsvPoolTransactor::StagePins::StagePins(const std::string& prefix)
    : hold_valid((prefix + "_hold_valid").c_str()),
      hold_ready((prefix + "_hold_ready").c_str()),
      drop_valid((prefix + "_drop_valid").c_str()),
      hold_first((prefix + "_hold_first").c_str()),
      hold_last((prefix + "_hold_last").c_str()),
      drop_first((prefix + "_drop_first").c_str()),
      held((prefix + "_held").c_str()),
      granted((prefix + "_granted").c_str()) {}

PsvPoolTransactor::PsvPoolTransactor(const sc_core::sc_module_name& name,
                                     const config::PipelineConfig& config, mem::ArmedFault fault,
                                     bool code_coverage)
    : PsvBufferPool(name, config.pipeline.timing),
      buffers_(checked(config).memory.psv_buffers),
      line_bytes_(config.psvLineBytes()),
      early_release_(fault, modules::kPsvPoolReleasesEarly),
      twin_(buffers_),
      clock_("clk", config.pipeline.clock_mhz),
      rst_n_("rst_n"),
      cfg_buffers_("cfg_buffers"),
      lock_valid_("lock_valid"),
      lock_ready_("lock_ready"),
      lock_fault_("lock_fault"),
      lock_buffer_("lock_buffer"),
      release_valid_("release_valid"),
      release_ready_("release_ready"),
      release_buffer_("release_buffer"),
      locked_mask_("locked"),
      locked_count_("locked_count"),
      stages_{std::make_unique<StagePins>("s1"), std::make_unique<StagePins>("s2")},
      block_(fault, code_coverage, "psv_pool"),
      work_("work") {
  block_.make<Vpsv_pool, Vpsv_pool__coverage, Vpsv_pool__mutants>(
      [this](auto block) { return bindBlock(std::move(block)); });
  cfg_buffers_.write(buffers_);
  SC_HAS_PROCESS(PsvPoolTransactor);
  SC_THREAD(run);
}

PsvPoolTransactor::~PsvPoolTransactor() = default;

template <class Block>
std::unique_ptr<sc_core::sc_module> PsvPoolTransactor::bindBlock(std::unique_ptr<Block> block) {
  Block& b = *block;
  b.clk_i(clock_.signal);
  b.rst_ni(rst_n_);
  b.cfg_buffers_i(cfg_buffers_);
  b.lock_valid_i(lock_valid_);
  b.lock_ready_o(lock_ready_);
  b.lock_buffer_o(lock_buffer_);
  b.lock_fault_i(lock_fault_);
  b.release_valid_i(release_valid_);
  b.release_ready_o(release_ready_);
  b.release_buffer_i(release_buffer_);
  StagePins& s1 = *stages_[kStage1];
  b.s1_hold_valid_i(s1.hold_valid);
  b.s1_hold_ready_o(s1.hold_ready);
  b.s1_hold_first_i(s1.hold_first);
  b.s1_hold_last_i(s1.hold_last);
  b.s1_drop_valid_i(s1.drop_valid);
  b.s1_drop_first_i(s1.drop_first);
  b.s1_held_o(s1.held);
  StagePins& s2 = *stages_[kStage2];
  b.s2_hold_valid_i(s2.hold_valid);
  b.s2_hold_ready_o(s2.hold_ready);
  b.s2_hold_first_i(s2.hold_first);
  b.s2_hold_last_i(s2.hold_last);
  b.s2_drop_valid_i(s2.drop_valid);
  b.s2_drop_first_i(s2.drop_first);
  b.s2_held_o(s2.held);
  b.locked_o(locked_mask_);
  b.locked_count_o(locked_count_);
  return block;
}

std::uint32_t PsvPoolTransactor::lineIndex(std::uint64_t line) const {
  return static_cast<std::uint32_t>(line / line_bytes_);
}

void PsvPoolTransactor::holdLines(std::uint64_t first, std::uint64_t last, Stage stage,
                                  const modules::StageWaits& waits) {
  waits.sync();  // the request goes on the pins at the stage's time
  StagePins& s = *stages_[stage];
  s.hold = std::make_pair(lineIndex(first), lineIndex(last));
  work_.notify(sc_core::SC_ZERO_TIME);
  // A copy: sc_time_stamp() refers to the kernel's time, which the wait moves on.
  // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
  const sc_core::sc_time asked = sc_core::sc_time_stamp();
  waits.stall(s.granted, "a PSV line the other stage holds", [&s] { return !s.hold; });
  ++s.holds;
  s.hold_wait += sc_core::sc_time_stamp() - asked;
}

void PsvPoolTransactor::releaseLines(std::uint64_t first, std::uint64_t /*last*/, Stage stage) {
  stages_[stage]->drops.push_back(lineIndex(first));
  work_.notify(sc_core::SC_ZERO_TIME);
}

bool PsvPoolTransactor::hasWork() const {
  if (lock_presented_.valid || release_presented_.valid || !lock.empty() || !release.empty()) {
    return true;
  }
  return std::any_of(stages_.begin(), stages_.end(),
                     [](const auto& s) { return s->hold || !s->drops.empty(); });
}

void PsvPoolTransactor::run() {
  block_.startCoverage();
  clock_.reset(rst_n_);
  for (;;) {
    clock_.fall();
    checkAssertions(name(), last_rise_);
    max_locked_ = std::max(max_locked_, locked_count_.read() + (faulted_lock_ ? 1u : 0u));
    const bool changed = driveInputs();
    if (!hasWork()) {
      wait(work_ | lock.arrived() | release.arrived());
      continue;
    }
    clock_.waitForRise();
    noteStalledLock();
    // The block's state changes only by a transfer: with none due and inputs its last edge
    // has seen, the clock stops until a request comes.
    if (!changed && !transferDue()) {
      if (!undriven()) wait(work_ | lock.arrived() | release.arrived());
      continue;
    }
    faulted_lock_ = false;
    coverPins();
    takeTransfers();
    clock_.rise();
    last_rise_ = sc_core::sc_time_stamp();
  }
}

bool PsvPoolTransactor::driveInputs() {
  // A request that is not a register access is answered here, as a bus decoder would.
  while (!lock_presented_.valid && !lock.empty()) {
    if (!isRegisterAccess(lock.front(), false, kLockRegister)) {
      lock.respond();
      continue;
    }
    lock_presented_ = {true, early_release_.fire(), false};
  }
  while (!release_presented_.valid && !release.empty()) {
    ::tlm::tlm_generic_payload& p = release.front();
    std::uint32_t b = 0;
    if (isRegisterAccess(p, true, kReleaseRegister)) std::memcpy(&b, p.get_data_ptr(), sizeof b);
    if (p.get_response_status() != ::tlm::TLM_OK_RESPONSE || b >= kMaxBuffers) {
      if (b >= kMaxBuffers) p.set_response_status(::tlm::TLM_GENERIC_ERROR_RESPONSE);
      release.respond();
      continue;
    }
    release_presented_.valid = true;
    release_buffer_.write(b);
  }
  bool changed = drive(lock_valid_, lock_presented_.valid);
  changed |= drive(lock_fault_, lock_presented_.valid && lock_presented_.fault);
  changed |= drive(release_valid_, release_presented_.valid);
  for (auto& s : stages_) {
    // A stage's hold waits for its own drops before it: a line let go and held again.
    const bool hold = s->hold && s->drops.size() <= 1;
    changed |= drive(s->hold_valid, hold);
    if (hold) {
      changed |= drive(s->hold_first, s->hold->first);
      changed |= drive(s->hold_last, s->hold->second);
    }
    changed |= drive(s->drop_valid, !s->drops.empty());
    if (!s->drops.empty()) changed |= drive(s->drop_first, s->drops.front());
  }
  return changed;
}

bool PsvPoolTransactor::transferDue() const {
  if ((lock_valid_.read() && lock_ready_.read()) || release_valid_.read()) return true;
  return std::any_of(stages_.begin(), stages_.end(), [](const auto& s) {
    return (s->hold_valid.read() && s->hold_ready.read()) || s->drop_valid.read();
  });
}

bool PsvPoolTransactor::undriven() const {
  if ((!lock_presented_.valid && !lock.empty()) ||
      (!release_presented_.valid && !release.empty())) {
    return true;
  }
  return std::any_of(stages_.begin(), stages_.end(), [](const auto& s) {
    return (s->hold && !s->hold_valid.read() && s->drops.size() <= 1) ||
           (!s->drops.empty() && !s->drop_valid.read());
  });
}

void PsvPoolTransactor::noteStalledLock() {
  if (lock_valid_.read() && !lock_ready_.read() && !lock_presented_.stalled) {
    lock_presented_.stalled = true;
    ++stalls_;
  }
}

void PsvPoolTransactor::checkLockAgainstTwin() {
  if (!lock_valid_.read()) return;
  const std::string where = "Stage 1's lock " + std::to_string(twin_locks_);
  if (!lock_ready_.read()) {
    if (!twin_.empty()) {
      modules::reportTwinDisagreement(name(), where, "no free buffer", "a free buffer");
    }
    return;
  }
  ++twin_locks_;
  if (twin_.empty()) {
    modules::reportTwinDisagreement(name(), where, "buffer " + std::to_string(lock_buffer_.read()),
                                    "no free buffer");
    return;
  }
  const std::uint32_t expected = twin_.take(lock_presented_.fault);
  if (lock_buffer_.read() != expected) {
    modules::reportTwinDisagreement(name(), where, "buffer " + std::to_string(lock_buffer_.read()),
                                    "buffer " + std::to_string(expected));
  }
}

void PsvPoolTransactor::coverPins() {
  const RtlPinCoverage& c = rtlPinCoverage();
  if (lock_valid_.read() && lock_ready_.read()) {
    c.pool_lock.sample(lock_presented_.stalled ? kLockAfterWaiting : kLockAtOnce);
    if (release_valid_.read() && release_ready_.read())
      c.pool_lock.sample(kLockWithReleaseAtItsEdge);
  }
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    StagePins& s = *stages_[i];
    if (!s.hold_valid.read()) continue;
    if (!s.hold_ready.read()) {
      s.waited = true;
      continue;
    }
    c.pool_hold.sample((i == 0 ? kHoldStage1AtOnce : kHoldStage2AtOnce) + (s.waited ? 1 : 0));
    s.waited = false;
  }
  const StagePins& s1 = *stages_[0];
  const StagePins& s2 = *stages_[1];
  if (s1.hold_valid.read() && s2.hold_valid.read() && s1.hold_first.read() <= s2.hold_last.read() &&
      s2.hold_first.read() <= s1.hold_last.read()) {
    c.pool_hold.sample(!s2.hold_ready.read()  ? kHoldTieWhileStage2Waits
                       : s1.hold_ready.read() ? kHoldTieGrantedToBoth
                                              : kHoldTieWonByStage2);
  }
}

void PsvPoolTransactor::takeTransfers() {
  // The TLM twin sees a release before a lock of the same edge, as the block does.
  if (release_valid_.read() && release_ready_.read()) {
    twin_.release(release_buffer_.read());
    release.respond();
    release_presented_ = {};
  }
  checkLockAgainstTwin();
  if (lock_valid_.read() && lock_ready_.read()) {
    const std::uint32_t b = lock_buffer_.read();
    std::memcpy(lock.front().get_data_ptr(), &b, sizeof b);
    lock.respond();
    ++locks_;
    faulted_lock_ = lock_presented_.fault;
    modules::unitCoverage().psv_pool.sample(lock_presented_.stalled ? modules::kLockStalled
                                                                    : modules::kLockImmediate);
    lock_presented_ = {};
  }
  for (auto& s : stages_) {
    if (s->hold_valid.read() && s->hold_ready.read()) {
      s->hold.reset();
      s->granted.notify(sc_core::SC_ZERO_TIME);
    }
    if (s->drop_valid.read()) s->drops.pop_front();
  }
}

void PsvPoolTransactor::traceSignals(sc_core::sc_trace_file* file, const std::string& scope) const {
  const std::string p = scope + ".";
  sc_core::sc_trace(file, clock_.signal, p + "clk");
  sc_core::sc_trace(file, rst_n_, p + "rst_n");
  sc_core::sc_trace(file, lock_valid_, p + "lock_valid");
  sc_core::sc_trace(file, lock_ready_, p + "lock_ready");
  sc_core::sc_trace(file, lock_buffer_, p + "lock_buffer");
  sc_core::sc_trace(file, lock_fault_, p + "lock_fault");
  sc_core::sc_trace(file, release_valid_, p + "release_valid");
  sc_core::sc_trace(file, release_buffer_, p + "release_buffer");
  sc_core::sc_trace(file, locked_mask_, p + "locked");
  sc_core::sc_trace(file, locked_count_, p + "locked_count");
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    const StagePins& s = *stages_[i];
    const std::string sp = p + "s" + std::to_string(i + 1) + "_";
    sc_core::sc_trace(file, s.hold_valid, sp + "hold_valid");
    sc_core::sc_trace(file, s.hold_ready, sp + "hold_ready");
    sc_core::sc_trace(file, s.hold_first, sp + "hold_first");
    sc_core::sc_trace(file, s.hold_last, sp + "hold_last");
    sc_core::sc_trace(file, s.drop_valid, sp + "drop_valid");
    sc_core::sc_trace(file, s.drop_first, sp + "drop_first");
    sc_core::sc_trace(file, s.held, sp + "held");
  }
}

std::vector<mem::Statistic> PsvPoolTransactor::statistics() const {
  std::vector<mem::Statistic> s =
      modules::psvPoolStatistics(buffers_, locks_, stalls_, max_locked_);
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    const std::string stage = "stage" + std::to_string(i + 1);
    s.push_back({stage + "_line_holds", "count",
                 "RTL: PSV line ranges " + stage + " held through the interlock's handshake",
                 static_cast<double>(stages_[i]->holds)});
    s.push_back({stage + "_line_hold_wait_time", "ns",
                 "RTL: time " + stage +
                     " waited from a hold's request to its grant (the TLM "
                     "interlock grants a free line at once)",
                 stages_[i]->hold_wait.to_seconds() * 1e9});
  }
  return s;
}

void PsvPoolTransactor::closeFrame() {
  locks_ = stalls_ = 0;
  for (auto& s : stages_) {
    s->holds = 0;
    s->hold_wait = sc_core::SC_ZERO_TIME;
  }
  max_locked_ = locked();
}

}  // namespace hsvsim::rtl
