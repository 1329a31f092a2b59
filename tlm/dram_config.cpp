#include "tlm/dram_config.h"

#include <algorithm>
#include <iterator>

namespace hsvsim::mem {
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
  c.t = {6, 6, 1, 6, 15, 3, 2, 3, 0, 2847, 28};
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
  c.t = {14, 12, 4, 14, 28, 12, 5, 8, 0, 7800, 100};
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
  c.t = {36, 24, 8, 36, 64, 32, 12, 7, 32, 3800, 240};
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
  auto powerOfTwo = [](std::uint64_t v) { return v != 0 && (v & (v - 1)) == 0; };
  require(c.channels >= 1 && c.channels <= 64, "channels", "must be 1..64");
  require(powerOfTwo(c.banks) && c.banks <= 64, "banks", "must be a power of two up to 64");
  require(c.bus_bits % 8 == 0 && c.bus_bits >= 8 && c.bus_bits <= 1024, "bus_bits",
          "must be a multiple of 8 in 8..1024");
  require(c.data_rate == 1 || c.data_rate == 2 || c.data_rate == 4 || c.data_rate == 8, "data_rate",
          "must be 1, 2, 4 or 8 beats per clock");
  // Each division below only with a divisor already found valid (data_rate 0 divided by 0).
  require(c.data_rate == 0 || (c.burst_length >= c.data_rate && c.burst_length % c.data_rate == 0 &&
                               c.burst_length <= 64),
          "burst_length", "must be a multiple of data_rate, at most 64");
  require(powerOfTwo(c.row_bytes) && c.row_bytes >= c.burstBytes() && c.row_bytes <= (1u << 20),
          "row_bytes", "must be a power of two, at least one burst and at most 1 MiB");
  require(c.clock_mhz >= 1.0 && c.clock_mhz <= 10000.0, "clock_mhz", "must be in [1, 10000]");
  const std::uint64_t all_rows = std::uint64_t{c.row_bytes} * c.channels * c.banks;
  require(c.capacity_bytes > 0 && (all_rows == 0 || c.capacity_bytes % all_rows == 0),
          "capacity_bytes", "must be a positive multiple of row_bytes * channels * banks");
  require(c.t.tRCD >= 1 && c.t.tCL >= 1 && c.t.tRP >= 1 && c.t.tRAS >= 1, "t",
          "tRCD, tCL, tRP and tRAS must be at least one cycle");
  require(c.t.tREFI == 0 || c.t.tRFC < c.t.tREFI, "t.tRFC", "must be shorter than tREFI");
  // Bounds that keep every delay, summed over a run, far inside SystemC's 64-bit time.
  const std::uint32_t timings[] = {c.t.tRCD, c.t.tCL,  c.t.tCWL, c.t.tRP,  c.t.tRAS,
                                   c.t.tWR,  c.t.tWTR, c.t.tRRD, c.t.tFAW, c.t.tRFC};
  require(*std::max_element(std::begin(timings), std::end(timings)) <= 10000, "t",
          "every timing but tREFI must be at most 10000 cycles");
  require(c.t.tREFI <= 1000000, "t.tREFI", "must be at most 1000000 cycles");
  return problems;
}

}  // namespace hsvsim::mem
