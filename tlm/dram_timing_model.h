#pragma once
// When a DRAM serves an access: per-bank row-buffer state with an open-page policy,
// activation limits (tRRD, tFAW), data-bus occupancy per channel, read-write turnaround
// and refresh, all in cycles of the command clock. Plain C++ (no SystemC), so that it can
// be tested against delays computed by hand; the TLM target (dram.h) wraps it.
//
// Simplifications, documented in docs/dram.md: without `command_bus` the command bus never
// conflicts (the loosely-timed mode, whose arrivals are not in time order); accesses are
// served in the order they are given (the controller of dram_controller.h chooses that
// order in the approximately-timed mode); a refresh starts at its scheduled time
// k * tREFI and closes every row of the channel.

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "config/dram_config.h"
#include "tlm/memory_coverage.h"

namespace hsvsim::mem {

struct DramAddress {
  std::uint32_t channel = 0, bank = 0;
  std::uint64_t row = 0;
  std::uint32_t column = 0;  // burst within the row
};

// Calls fn(address, bytes) for each part of an access: its bytes within one channel
// interleave chunk (one channel, bank and row; DramTimingModel::decode), in address order.
template <typename Fn>
void forEachInterleavePart(const config::DramConfig& config, std::uint64_t address,
                           std::uint64_t bytes, Fn&& fn) {
  const std::uint64_t chunk = config.interleaveBytes();
  const std::uint64_t end = address + std::max<std::uint64_t>(bytes, 1);
  while (address < end) {
    const std::uint64_t part_end = std::min(end, (address / chunk + 1) * chunk);
    fn(address, part_end - address);
    address = part_end;
  }
}

enum class RowOutcome : std::uint8_t { Hit, Miss, Conflict };

struct DramChannelStats {
  std::uint64_t bursts_read = 0, bursts_written = 0;
  std::uint64_t row_hits = 0, row_misses = 0, row_conflicts = 0;
  std::uint64_t refreshes = 0;
  std::uint64_t data_busy_cycles = 0;

  DramChannelStats& operator+=(const DramChannelStats& o);
};

class DramTimingModel {
 public:
  // command_bus: each command (PRE, ACT, RD, WR) takes a command-clock cycle of its
  // channel's command bus, one command per cycle; accesses must then come in time order.
  explicit DramTimingModel(const config::DramConfig& config, bool command_bus = false);

  // Address mapping, low to high: byte in burst, burst in interleave chunk, channel, chunk
  // in row (with the burst in chunk, the column), bank, row. The chunk is
  // dram.channel_interleave_bytes, a whole row by default.
  DramAddress decode(std::uint64_t address) const;

  // Serves `bytes` bytes from `address` (they may span bursts, rows and channels) for a
  // request arriving at `arrival`; returns the cycle at which its last data beat ends.
  std::uint64_t access(std::uint64_t arrival, std::uint64_t address, std::uint64_t bytes,
                       bool write);

  // Whether an access to `a` now would find its row open (a row hit).
  bool rowOpen(const DramAddress& a) const {
    const Bank& b = channels_[a.channel].banks[a.bank];
    return b.open && b.row == a.row;
  }
  // The cycle of the last column command given to the bank (0 before any).
  std::uint64_t lastColumnCommand(std::uint32_t channel, std::uint32_t bank) const {
    return channels_[channel].banks[bank].last_cas;
  }

  // The cycles requests spent in the DRAM (from arrival to their last data) and, of those,
  // the cycles beyond what the request would have taken alone in its channel with the
  // same open rows: waiting for banks, the data bus or a refresh held by others, or in a
  // controller's queue. A high share means a saturated DRAM (bandwidth), a low one an idle
  // DRAM that a unit waits on (latency).
  struct Occupancy {
    std::uint64_t residence_cycles = 0, contention_cycles = 0;
  };
  const Occupancy& occupancy() const { return occupancy_; }
  // A request waited `cycles` in a controller's queue before its access.
  void addQueueing(std::uint64_t cycles) {
    occupancy_.residence_cycles += cycles;
    occupancy_.contention_cycles += cycles;
  }

  const config::DramConfig& config() const { return config_; }
  const std::vector<DramChannelStats>& channelStats() const { return stats_; }
  DramChannelStats totals() const;
  // The counts above and the occupancy are the frame's (tlm/statistics.h); this is the
  // run's so far, and closeFrame() starts the next frame.
  DramChannelStats runTotals() const;
  void closeFrame();

 private:
  struct Bank {
    bool open = false;
    std::uint64_t row = 0;
    std::uint64_t act_ready = 0;  // earliest ACT
    std::uint64_t cas_ready = 0;  // earliest CAS
    std::uint64_t pre_ready = 0;  // earliest PRE
    std::uint64_t last_cas = 0;   // the last column command
  };
  // The command-bus cycles of one channel taken from the earliest cycle still to come.
  class CommandSlots {
   public:
    // The first free cycle at or after `earliest`, taken.
    std::uint64_t take(std::uint64_t earliest);
    // Forgets the cycles before `cycle`: no command is placed there any more.
    void forgetBefore(std::uint64_t cycle);

   private:
    std::uint64_t base_ = 0;
    std::deque<bool> taken_;  // taken_[i]: cycle base_ + i
  };
  struct Channel {
    std::vector<Bank> banks;
    std::uint64_t bus_free = 0;        // data bus idle from here
    std::uint64_t write_data_end = 0;  // end of the last write burst
    std::uint64_t last_act = 0;
    bool any_act = false;
    std::deque<std::uint64_t> recent_acts;  // the last four ACTs, for tFAW
    std::uint64_t next_refresh = 0;
    CommandSlots commands;
  };

  // Division by a constant of the configuration: a shift and a mask when it is a power of
  // two (burst sizes, rows and banks usually are), so that decoding costs no divisions.
  class Divisor {
   public:
    explicit Divisor(std::uint64_t d) : d_(d), power_of_two_((d & (d - 1)) == 0) {
      while ((std::uint64_t{1} << shift_) < d) ++shift_;
    }
    std::uint64_t quotient(std::uint64_t x) const { return power_of_two_ ? x >> shift_ : x / d_; }
    std::uint64_t remainder(std::uint64_t x) const { return power_of_two_ ? x & (d_ - 1) : x % d_; }
    std::uint64_t d() const { return d_; }

   private:
    std::uint64_t d_;
    bool power_of_two_;
    unsigned shift_ = 0;
  };

  std::uint64_t burst(std::uint64_t arrival, const DramAddress& a, bool write);
  // Cycles an access of `bursts` bursts starting at `a` takes with nothing else in its
  // channel.
  std::uint64_t unloadedCycles(const DramAddress& a, std::uint64_t bursts, bool write) const;
  // The refreshes due by `cycle`; returns the end of the last (0 when none was due).
  std::uint64_t refreshUntil(Channel& ch, DramChannelStats& st, std::uint64_t cycle);
  std::uint64_t activationSlot(const Channel& ch, std::uint64_t earliest) const;

  // A command at `earliest` or the first free command cycle after it.
  std::uint64_t command(Channel& ch, std::uint64_t earliest) {
    return command_bus_ ? ch.commands.take(earliest) : earliest;
  }

  config::DramConfig config_;
  bool command_bus_;
  Divisor burst_bytes_, bursts_per_chunk_, chunks_per_row_, channel_count_, bank_count_;
  std::vector<Channel> channels_;
  std::vector<DramChannelStats> stats_;
  Occupancy occupancy_;
  DramChannelStats earlier_;  // the frames before this one, over every channel
  Coverpoint& coverage_;
};

}  // namespace hsvsim::mem
