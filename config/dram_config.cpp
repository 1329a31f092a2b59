#include "config/dram_config.h"

namespace hsvsim::config {
namespace {

DramConfig ddr2004() {
  DramConfig c;
  c.name = "ddr-2004";
  c.channels = 4;
  c.banks = 4;
  c.row_bytes = 2048;
  c.bus_bits = 64;
  c.burst_length = 4;
  c.data_rate = 2;
  c.clock_mhz = 365.0;
  c.capacity_bytes = 256ull << 20;
  c.t.tRCD = 6;
  c.t.tCL = 6;
  c.t.tCWL = 1;
  c.t.tRP = 6;
  c.t.tRAS = 15;
  c.t.tWR = 3;
  c.t.tWTR = 2;
  c.t.tRRD = 3;
  c.t.tFAW = 0;
  c.t.tREFI = 2847;
  c.t.tRFC = 28;
  c.source =
      "ATI Radeon 9800 XT (2003): 256-bit bus as four 64-bit channels, 365 MHz DDR, "
      "23.4 GB/s peak. Timings are representative of 2.8 ns DDR graphics SDRAM of "
      "2003-2004 (tRCD, tRP about 16 ns; tRAS about 41 ns; JEDEC DDR refresh: tREFI 7.8 us, "
      "tRFC about 75 ns), not one part's datasheet.";
  return c;
}

DramConfig gddr3() {
  DramConfig c;
  c.name = "gddr3";
  c.channels = 8;
  c.banks = 8;
  c.row_bytes = 2048;
  c.bus_bits = 32;
  c.burst_length = 8;
  c.data_rate = 2;
  c.clock_mhz = 1000.0;
  c.capacity_bytes = 512ull << 20;
  c.t.tRCD = 14;
  c.t.tCL = 12;
  c.t.tCWL = 4;
  c.t.tRP = 14;
  c.t.tRAS = 28;
  c.t.tWR = 12;
  c.t.tWTR = 5;
  c.t.tRRD = 8;
  c.t.tFAW = 0;
  c.t.tREFI = 7800;
  c.t.tRFC = 100;
  c.source =
      "A 256-bit GDDR3 board of 2006-2008 (eight 32-bit devices, 1 GHz, 2 Gbit/s per pin, "
      "64 GB/s peak). Timings are representative of GDDR3 at 1 GHz (tRCD, tRP 14 ns; "
      "CL 12; tREFI 7.8 us; tRFC 100 ns), not one part's datasheet.";
  return c;
}

DramConfig gddr6() {
  DramConfig c;
  c.name = "gddr6";
  c.channels = 16;
  c.banks = 16;
  c.row_bytes = 2048;
  c.bus_bits = 16;
  c.burst_length = 16;
  c.data_rate = 8;
  c.clock_mhz = 2000.0;
  c.capacity_bytes = 8ull << 30;
  c.t.tRCD = 36;
  c.t.tCL = 24;
  c.t.tCWL = 8;
  c.t.tRP = 36;
  c.t.tRAS = 64;
  c.t.tWR = 32;
  c.t.tWTR = 12;
  c.t.tRRD = 7;
  c.t.tFAW = 32;
  c.t.tREFI = 3800;
  c.t.tRFC = 240;
  c.source =
      "A 256-bit GDDR6 board (eight devices of two 16-bit channels, 16 Gbit/s per pin, "
      "512 GB/s peak), command clock 2 GHz. Timings are representative of GDDR6 "
      "(tRCD, tRP 18 ns; CL 12 ns; tFAW 16 ns; tREFI 1.9 us; tRFC 120 ns), not one part's "
      "datasheet.";
  return c;
}

// Every preset, in the order listed to users; each carries its own name.
constexpr DramConfig (*kPresets[])() = {ddr2004, gddr3, gddr6};

}  // namespace

std::optional<DramConfig> dramPreset(std::string_view name) {
  for (auto preset : kPresets) {
    DramConfig c = preset();
    if (c.name == name) return c;
  }
  return std::nullopt;
}

std::vector<std::string> dramPresetNames() {
  std::vector<std::string> names;
  for (auto preset : kPresets) names.push_back(preset().name);
  return names;
}

std::vector<std::string> validate(const DramConfig& c) {
  std::vector<std::string> problems;
  auto require = [&](bool ok, const char* key, const char* what) {
    if (!ok) problems.push_back(std::string("dram.") + key + ": " + what);
  };
  require(c.data_rate != 0 && c.burst_length >= c.data_rate && c.burst_length % c.data_rate == 0,
          "burst_length", "must be a multiple of data_rate");
  require(c.row_bytes >= c.burstBytes(), "row_bytes", "must hold at least one burst");
  const std::uint32_t chunk = c.interleaveBytes();
  require(chunk >= c.burstBytes() && chunk <= c.row_bytes && (chunk & (chunk - 1)) == 0,
          "channel_interleave_bytes",
          "must be 0 (a row) or a power of two from one burst to row_bytes");
  const std::uint64_t all_rows = std::uint64_t{c.row_bytes} * c.channels * c.banks;
  require(all_rows != 0 && c.capacity_bytes % all_rows == 0, "capacity_bytes",
          "must be a multiple of row_bytes * channels * banks");
  require(c.t.tREFI == 0 || c.t.tRFC < c.t.tREFI, "t.tRFC", "must be shorter than tREFI");
  require(c.write_drain_high <= c.queue_depth, "write_drain_high", "must be at most queue_depth");
  require(c.write_drain_low < c.write_drain_high, "write_drain_low",
          "must be below write_drain_high");
  return problems;
}

std::vector<std::string> dramSchedulerNames() {
  return {"fcfs", "fr-fcfs"};
}

}  // namespace hsvsim::config
