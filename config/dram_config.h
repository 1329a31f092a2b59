#pragma once
// Organisation and timing of a DRAM subsystem, in cycles of the DRAM command clock, and the
// presets of docs/configuration.md. Plain data: the timing model and the TLM target read it.
// The namespace is hsvsim::mem, not hsvsim::tlm, so that it never shadows TLM-2.0's ::tlm.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsvsim::config {

struct DramTimings {
  std::uint32_t tRCD = 0;   // ACT to CAS
  std::uint32_t tCL = 0;    // read CAS to first data
  std::uint32_t tCWL = 0;   // write CAS to first data
  std::uint32_t tRP = 0;    // PRE to ACT
  std::uint32_t tRAS = 0;   // ACT to PRE
  std::uint32_t tWR = 0;    // end of write data to PRE
  std::uint32_t tWTR = 0;   // end of write data to read CAS
  std::uint32_t tRRD = 0;   // ACT to ACT, different banks
  std::uint32_t tFAW = 0;   // window holding at most four ACTs (0: no limit)
  std::uint32_t tREFI = 0;  // refresh interval (0: no refresh)
  std::uint32_t tRFC = 0;   // refresh duration
};

// The controller's scheduler (dram.scheduler, docs/dram.md): first come first served, or
// first-ready FR-FCFS (row hits first, reads before writes outside a write drain).
enum class DramScheduler : std::uint8_t { Fcfs, FrFcfs };

struct DramConfig {
  std::string name;
  std::uint32_t channels = 1;
  std::uint32_t banks = 4;         // per channel
  std::uint32_t row_bytes = 2048;  // row buffer (page) size per bank
  // Consecutive bytes in one channel before the next channel's; 0: a whole row. 256 bytes
  // spread a run of tiles over every channel (docs/dram.md, "Address mapping").
  std::uint32_t channel_interleave_bytes = 256;
  std::uint32_t bus_bits = 64;     // data bus width per channel
  std::uint32_t burst_length = 4;  // beats per burst
  std::uint32_t data_rate = 2;     // beats per command-clock cycle (2: DDR)
  double clock_mhz = 365.0;        // command clock
  std::uint64_t capacity_bytes = 256ull << 20;
  DramTimings t;
  std::string source;  // where the numbers come from

  // The controller of the approximately-timed mode (docs/dram.md): request-queue entries
  // per channel, the scheduler, and the write-queue watermarks of FR-FCFS's write drain.
  std::uint32_t queue_depth = 16;
  DramScheduler scheduler = DramScheduler::FrFcfs;
  std::uint32_t write_drain_high = 12, write_drain_low = 4;

  std::uint32_t burstBytes() const { return bus_bits / 8 * burst_length; }
  std::uint32_t interleaveBytes() const {
    return channel_interleave_bytes == 0 ? row_bytes : channel_interleave_bytes;
  }
  // Cycles one burst occupies the data bus.
  std::uint32_t burstCycles() const { return burst_length / data_rate; }
  double clockPeriodPs() const { return 1.0e6 / clock_mhz; }
  // Peak bandwidth of all channels, bytes per second.
  double peakBytesPerSecond() const {
    return static_cast<double>(channels) * bus_bits / 8.0 * data_rate * clock_mhz * 1.0e6;
  }
};

// The preset named `name` (ddr-2004, gddr3, gddr6), or nothing.
std::optional<DramConfig> dramPreset(std::string_view name);
std::vector<std::string> dramPresetNames();

// The rules between a configuration's fields (each field's own range is the parameter
// table's, config/parameter_table.cpp); returns the problems, each naming its key.
std::vector<std::string> validate(const DramConfig& config);

// The names of dram.scheduler, in the order of DramScheduler.
std::vector<std::string> dramSchedulerNames();

}  // namespace hsvsim::config
