#include "tlm/dram_timing_model.h"

#include <algorithm>

namespace hsvsim::mem {

std::uint64_t DramTimingModel::CommandSlots::take(std::uint64_t earliest) {
  std::uint64_t cycle = std::max(earliest, base_);
  while (cycle - base_ < taken_.size() && taken_[cycle - base_]) ++cycle;
  if (cycle - base_ >= taken_.size()) taken_.resize(cycle - base_ + 1, false);
  taken_[cycle - base_] = true;
  return cycle;
}

void DramTimingModel::CommandSlots::forgetBefore(std::uint64_t cycle) {
  while (base_ < cycle && !taken_.empty()) {
    taken_.pop_front();
    ++base_;
  }
  base_ = std::max(base_, cycle);
}

DramTimingModel::DramTimingModel(const config::DramConfig& config, bool command_bus)
    : config_(config),
      command_bus_(command_bus),
      burst_bytes_(config.burstBytes()),
      bursts_per_chunk_(config.interleaveBytes() / config.burstBytes()),
      chunks_per_row_(config.row_bytes / config.interleaveBytes()),
      channel_count_(config.channels),
      bank_count_(config.banks),
      channels_(config.channels),
      stats_(config.channels),
      coverage_(dramCoverage()) {
  for (Channel& ch : channels_) {
    ch.banks.resize(config.banks);
    ch.next_refresh = config.t.tREFI;
  }
}

DramAddress DramTimingModel::decode(std::uint64_t address) const {
  const std::uint64_t burst_index = burst_bytes_.quotient(address);
  const std::uint64_t chunk = bursts_per_chunk_.quotient(burst_index);
  const std::uint64_t chunk_in_channel = channel_count_.quotient(chunk);
  const std::uint64_t bank_chunk = chunks_per_row_.quotient(chunk_in_channel);
  DramAddress a;
  a.column = static_cast<std::uint32_t>(chunks_per_row_.remainder(chunk_in_channel) *
                                            bursts_per_chunk_.d() +
                                        bursts_per_chunk_.remainder(burst_index));
  a.channel = static_cast<std::uint32_t>(channel_count_.remainder(chunk));
  a.bank = static_cast<std::uint32_t>(bank_count_.remainder(bank_chunk));
  a.row = bank_count_.quotient(bank_chunk);
  return a;
}

DramChannelStats& DramChannelStats::operator+=(const DramChannelStats& o) {
  bursts_read += o.bursts_read;
  bursts_written += o.bursts_written;
  row_hits += o.row_hits;
  row_misses += o.row_misses;
  row_conflicts += o.row_conflicts;
  refreshes += o.refreshes;
  data_busy_cycles += o.data_busy_cycles;
  return *this;
}

DramChannelStats DramTimingModel::totals() const {
  DramChannelStats t;
  for (const DramChannelStats& s : stats_) t += s;
  return t;
}

DramChannelStats DramTimingModel::runTotals() const {
  DramChannelStats t = earlier_;
  t += totals();
  return t;
}

void DramTimingModel::closeFrame() {
  earlier_ = runTotals();
  for (DramChannelStats& s : stats_) s = DramChannelStats{};
  occupancy_ = Occupancy{};
}

std::uint64_t DramTimingModel::refreshUntil(Channel& ch, DramChannelStats& st,
                                            std::uint64_t cycle) {
  const config::DramTimings& t = config_.t;
  std::uint64_t end = 0;
  if (t.tREFI == 0) return end;
  while (ch.next_refresh <= cycle) {
    end = ch.next_refresh + t.tRFC;
    for (Bank& b : ch.banks) {
      b.open = false;
      b.act_ready = std::max(b.act_ready, end);
    }
    ++st.refreshes;
    ch.next_refresh += t.tREFI;
  }
  return end;
}

std::uint64_t DramTimingModel::activationSlot(const Channel& ch, std::uint64_t earliest) const {
  const config::DramTimings& t = config_.t;
  std::uint64_t slot = earliest;
  if (ch.any_act) slot = std::max(slot, ch.last_act + t.tRRD);
  if (t.tFAW != 0 && ch.recent_acts.size() == 4)
    slot = std::max(slot, ch.recent_acts.front() + t.tFAW);
  return slot;
}

std::uint64_t DramTimingModel::burst(std::uint64_t arrival, const DramAddress& a, bool write) {
  const config::DramTimings& t = config_.t;
  Channel& ch = channels_[a.channel];
  DramChannelStats& st = stats_[a.channel];
  // A refresh that is due before the request is served closes the rows first.
  const std::uint64_t refresh_end = refreshUntil(ch, st, arrival);
  if (refresh_end > arrival) coverage_.sample(kDramRefreshCollision, write ? 1 : 0);
  if (command_bus_) ch.commands.forgetBefore(arrival);
  Bank& bank = ch.banks[a.bank];

  std::uint64_t cas;
  if (bank.open && bank.row == a.row) {
    ++st.row_hits;
    coverage_.sample(kDramRowHit, write ? 1 : 0);
    cas = std::max(arrival, bank.cas_ready);
  } else {
    std::uint64_t act_earliest = std::max(arrival, bank.act_ready);
    if (bank.open) {
      ++st.row_conflicts;
      coverage_.sample(kDramRowConflict, write ? 1 : 0);
      const std::uint64_t pre = command(ch, std::max(arrival, bank.pre_ready));
      act_earliest = std::max(act_earliest, pre + t.tRP);
    } else {
      ++st.row_misses;
      coverage_.sample(kDramRowMiss, write ? 1 : 0);
    }
    const std::uint64_t act = command(ch, activationSlot(ch, act_earliest));
    ch.last_act = act;
    ch.any_act = true;
    ch.recent_acts.push_back(act);
    if (ch.recent_acts.size() > 4) ch.recent_acts.pop_front();
    bank.open = true;
    bank.row = a.row;
    bank.pre_ready = act + t.tRAS;
    cas = std::max(act + t.tRCD, bank.cas_ready);
  }

  const std::uint64_t latency = write ? t.tCWL : t.tCL;
  // The data bus must be free when this burst's data would start.
  if (ch.bus_free > cas + latency) cas = ch.bus_free - latency;
  // Write-to-read turnaround.
  if (!write && ch.write_data_end != 0) cas = std::max(cas, ch.write_data_end + t.tWTR);
  cas = command(ch, cas);
  bank.last_cas = cas;
  const std::uint64_t data_start = cas + latency;
  const std::uint64_t data_end = data_start + config_.burstCycles();

  ch.bus_free = data_end;
  bank.cas_ready = cas + config_.burstCycles();
  st.data_busy_cycles += config_.burstCycles();
  if (write) {
    ch.write_data_end = data_end;
    bank.pre_ready = std::max(bank.pre_ready, data_end + t.tWR);
    ++st.bursts_written;
  } else {
    // A row is closed only after its last read command has had its burst (read to
    // precharge).
    bank.pre_ready = std::max(bank.pre_ready, cas + config_.burstCycles());
    ++st.bursts_read;
  }
  return data_end;
}

std::uint64_t DramTimingModel::unloadedCycles(const DramAddress& a, std::uint64_t bursts,
                                              bool write) const {
  const config::DramTimings& t = config_.t;
  const Bank& bank = channels_[a.channel].banks[a.bank];
  const std::uint64_t open = !bank.open ? t.tRCD : bank.row == a.row ? 0 : t.tRP + t.tRCD;
  return open + (write ? t.tCWL : t.tCL) + bursts * config_.burstCycles();
}

std::uint64_t DramTimingModel::access(std::uint64_t arrival, std::uint64_t address,
                                      std::uint64_t bytes, bool write) {
  const std::uint64_t first = burst_bytes_.quotient(address);
  const std::uint64_t last = burst_bytes_.quotient(address + std::max<std::uint64_t>(bytes, 1) - 1);
  const std::uint64_t alone =
      unloadedCycles(decode(first * config_.burstBytes()), last - first + 1, write);
  std::uint64_t done = arrival;
  for (std::uint64_t b = first; b <= last; ++b) {
    done = std::max(done, burst(arrival, decode(b * config_.burstBytes()), write));
  }
  occupancy_.residence_cycles += done - arrival;
  if (done - arrival > alone) occupancy_.contention_cycles += done - arrival - alone;
  return done;
}

}  // namespace hsvsim::mem
