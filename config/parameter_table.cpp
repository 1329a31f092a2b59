#include "config/parameter_table.h"

#include <algorithm>
#include <array>

#include "config/pipeline_config.h"

namespace hsvsim::config {
namespace {

using Json = nlohmann::json;

// The accessor of a field, for the table below.
#define HSVSIM_FIELD(member) [](PipelineConfig& c) -> ParameterField { return &c.member; }
// The accessor of an enumeration's field, whose choices name its enumerators in order.
#define HSVSIM_ENUM(member) [](PipelineConfig& c) -> ParameterField { return enumField(c.member); }

Parameter number(std::string key, std::string unit, double min, double max,
                 std::function<ParameterField(PipelineConfig&)> field, std::string description,
                 NumberRule rule = NumberRule::None) {
  Parameter p;
  p.key = std::move(key);
  p.unit = std::move(unit);
  p.min = min;
  p.max = max;
  p.rule = rule;
  p.field = std::move(field);
  p.description = std::move(description);
  return p;
}

Parameter choice(std::string key, std::string unit, std::vector<Json> choices,
                 std::function<ParameterField(PipelineConfig&)> field, std::string description) {
  Parameter p =
      number(std::move(key), std::move(unit), 0, 0, std::move(field), std::move(description));
  p.choices = std::move(choices);
  return p;
}

Parameter flag(std::string key, std::function<ParameterField(PipelineConfig&)> field,
               std::string description) {
  return number(std::move(key), "", 0, 0, std::move(field), std::move(description));
}

// A unit's request queue: the memory requests it keeps in flight before it waits.
Parameter outstanding(const std::string& unit, std::function<ParameterField(PipelineConfig&)> field,
                      const std::string& which) {
  return number(unit + ".outstanding", "requests", 1, 1024, std::move(field),
                "memory requests " + which + " keeps in flight before it waits");
}

void addUnits(std::vector<Parameter>& t) {
  t.push_back(number("pipeline.clock_mhz", "MHz", 1, 100000, HSVSIM_FIELD(pipeline.clock_mhz),
                     "core clock of every unit"));
  t.push_back(number("pipeline.fifo_depth", "tokens", 1, 65536, HSVSIM_FIELD(pipeline.fifo_depth),
                     "depth of each FIFO between units"));
  t.push_back(number("pipeline.quantum_ns", "ns", 1, 1e9, HSVSIM_FIELD(pipeline.quantum_ns),
                     "temporal-decoupling quantum"));
  t.push_back(number("pipeline.watchdog_us", "us", 1, 1e9, HSVSIM_FIELD(pipeline.watchdog_us),
                     "simulated time without progress that stops a run"));
  std::vector<Json> modes;
  for (const std::string& name : timingModeNames()) modes.emplace_back(name);
  t.push_back(choice("pipeline.timing", "", modes, HSVSIM_ENUM(pipeline.timing),
                     "lt: loosely timed (b_transport, temporal decoupling; fast); at: "
                     "approximately timed (nb_transport's four phases, queues, back-pressure)"));
  t.push_back(flag("pipeline.protocol_checks", HSVSIM_FIELD(pipeline.protocol_checks),
                   "the TLM-2.0 base-protocol checker on every socket binding of the memory "
                   "system (slower; the test suite runs with it)"));
  t.push_back(choice("frame.tile_size", "pixels", {4, 8, 16, 32}, HSVSIM_FIELD(frame.tile_size),
                     "tile size of every unit and of the golden model it is checked against"));
  t.push_back(number("setup.cycles_per_triangle", "cycles", 1, 100000,
                     HSVSIM_FIELD(setup.cycles_per_triangle), "per set-up triangle"));
  t.push_back(number("z.pixels_per_clock", "pixels", 1, 4096, HSVSIM_FIELD(z.pixels_per_clock),
                     "depth pre-pass throughput"));
  t.push_back(outstanding("z", HSVSIM_FIELD(z.outstanding), "the Z unit"));
  t.push_back(number("z.compression", "", 0, 1, HSVSIM_FIELD(z.compression),
                     "fraction of Z traffic lossless compression saves"));
  t.back().max_open = true;
  t.push_back(number("stage1.tiles_per_clock", "tiles", 1, 4096,
                     HSVSIM_FIELD(stage1.tiles_per_clock),
                     "(triangle, tile) pairs Stage 1 classifies per clock"));
  t.push_back(outstanding("stage1", HSVSIM_FIELD(stage1.outstanding), "Stage 1"));
  t.push_back(number("stage1.prefetch_lines", "lines", 0, 1024, HSVSIM_FIELD(stage1.prefetch_lines),
                     "PSV lines whose loads go out ahead of the tile classifier (0: a line is "
                     "loaded when the rasterizer reaches it)"));
  t.push_back(outstanding("delay_stream", HSVSIM_FIELD(delay_stream.outstanding),
                          "each port of the delay-stream controller"));
  t.push_back(number("delay_stream.history_entries", "vertices", 2,
                     golden::VertexHistory::kMaxEntries, HSVSIM_FIELD(delay_stream.history_entries),
                     "vertices the delay stream's compression remembers: a vertex found there "
                     "costs its index instead of 16 bytes; a triangle's header is 3 x (1 + log2 "
                     "entries) bits in whole bytes (docs/accounting.md)",
                     NumberRule::PowerOfTwo));
  t.push_back(number("stage1.clear_block_pixels", "pixels", 4, 256,
                     HSVSIM_FIELD(stage1.clear_block_pixels),
                     "side of the square pixel block whose PSV entries Stage 1 clears at once, on "
                     "its first touch in a volume (paper, Section 5: 32)",
                     NumberRule::PowerOfTwo));
  t.push_back(flag("stage1.shared_sample", HSVSIM_FIELD(stage1.shared_sample),
                   "four tiles in a 2x2 group share one sample point and PSV stencil (paper, "
                   "Section 5.1; a group within one clear block; docs/hardware.md)"));
  t.push_back(number("stage2.tiles_per_clock", "tiles", 1, 4096,
                     HSVSIM_FIELD(stage2.tiles_per_clock), "pairs Stage 2 examines per clock"));
  t.push_back(number("stage2.pixels_per_clock", "pixels", 1, 4096,
                     HSVSIM_FIELD(stage2.pixels_per_clock),
                     "per-pixel depth tests and stencil operations per clock"));
  t.push_back(outstanding("stage2", HSVSIM_FIELD(stage2.outstanding), "Stage 2"));
  t.push_back(number("stage2.prefetch_tiles", "tiles", 1, 1024, HSVSIM_FIELD(stage2.prefetch_tiles),
                     "tiles whose depth and stencil reads go out ahead of the pixel work"));
  t.push_back(number("stage2.prefetch_lines", "lines", 0, 1024, HSVSIM_FIELD(stage2.prefetch_lines),
                     "PSV lines whose loads go out ahead of the examination of their pairs (H, "
                     "H+DB; 0: a line is loaded when reached)"));
  t.push_back(choice("stage2.depth_bounds_test", "",
                     {golden::kDepthBoundsTestNames.begin(), golden::kDepthBoundsTestNames.end()},
                     HSVSIM_ENUM(stage2.depth_bounds_test),
                     "DB's depth-bounds test: tile (a tile whose depth range lies outside the "
                     "bounds is skipped whole) or pixel (every pixel zmin / zmax leave reads its "
                     "depth, as the paper's DB row implies)"));
  t.push_back(choice("stage2.depth_reads", "", {kDepthReadsNames.begin(), kDepthReadsNames.end()},
                     HSVSIM_ENUM(stage2.depth_reads),
                     "which (triangle, tile) pairs read the tile's depth: all it rasterizes, or "
                     "undecided, only those whose per-pixel depth test zmin / zmax leave open "
                     "(or DB's per-pixel bounds test needs)"));
  t.push_back(choice("stage2.smin_smax_bits", "bits", {8, 1}, HSVSIM_FIELD(stage2.smin_smax_bits),
                     "Smin / Smax encoding: 8, or 1 for the shadow-only encoding of Section 5.1"));
  t.push_back(number("lighting.tiles_per_clock", "tiles", 1, 4096,
                     HSVSIM_FIELD(lighting.tiles_per_clock),
                     "tiles the lighting pass examines per clock"));
  t.push_back(number("lighting.pixels_per_clock", "pixels", 1, 4096,
                     HSVSIM_FIELD(lighting.pixels_per_clock), "shaded pixels per clock"));
  t.push_back(outstanding("lighting", HSVSIM_FIELD(lighting.outstanding), "the lighting pass"));
  t.push_back(number("lighting.prefetch_tiles", "tiles", 1, 1024,
                     HSVSIM_FIELD(lighting.prefetch_tiles),
                     "tiles whose stencil reads go out ahead of their shading"));
}

void addDram(std::vector<Parameter>& t) {
  std::vector<Json> presets;
  for (const std::string& name : dramPresetNames()) presets.emplace_back(name);
  t.push_back(choice("dram.preset", "", presets, HSVSIM_FIELD(memory.dram.name),
                     "the base values of every other dram.* key (docs/configuration.md, "
                     "Presets); read first, whatever its place in the document"));
  t.push_back(number("dram.channels", "", 1, 64, HSVSIM_FIELD(memory.dram.channels),
                     "independent channels, each with its own banks and data bus"));
  t.push_back(number("dram.banks", "", 1, 64, HSVSIM_FIELD(memory.dram.banks), "banks per channel",
                     NumberRule::PowerOfTwo));
  t.push_back(number("dram.row_bytes", "bytes", 1, 1 << 20, HSVSIM_FIELD(memory.dram.row_bytes),
                     "row-buffer (page) size per bank, at least one burst",
                     NumberRule::PowerOfTwo));
  t.push_back(number("dram.channel_interleave_bytes", "bytes", 0, 1 << 20,
                     HSVSIM_FIELD(memory.dram.channel_interleave_bytes),
                     "consecutive bytes in one channel before the next: a power of two from one "
                     "burst to row_bytes; 0 for a whole row"));
  t.push_back(number("dram.bus_bits", "bits", 8, 1024, HSVSIM_FIELD(memory.dram.bus_bits),
                     "data-bus width per channel", NumberRule::MultipleOf8));
  t.push_back(number("dram.burst_length", "beats", 1, 64, HSVSIM_FIELD(memory.dram.burst_length),
                     "beats per burst, a multiple of data_rate; one burst is bus_bits / 8 * "
                     "burst_length bytes"));
  t.push_back(choice("dram.data_rate", "beats / cycle", {1, 2, 4, 8},
                     HSVSIM_FIELD(memory.dram.data_rate), "1 SDR, 2 DDR, 4 or 8 (GDDR6-style)"));
  t.push_back(number("dram.clock_mhz", "MHz", 1, 10000, HSVSIM_FIELD(memory.dram.clock_mhz),
                     "command clock; every dram.t.* timing is in its cycles"));
  t.push_back(number("dram.capacity_bytes", "bytes", 1, 1099511627776.0,
                     HSVSIM_FIELD(memory.dram.capacity_bytes),
                     "a multiple of row_bytes * channels * banks"));
  std::vector<Json> schedulers;
  for (const std::string& name : dramSchedulerNames()) schedulers.emplace_back(name);
  t.push_back(number("dram.queue_depth", "requests", 1, 1024, HSVSIM_FIELD(memory.dram.queue_depth),
                     "request-queue entries per channel of the controller (at); loosely timed, the "
                     "writes a channel holds"));
  t.push_back(choice("dram.scheduler", "", schedulers, HSVSIM_ENUM(memory.dram.scheduler),
                     "the DRAM's scheduler: fcfs, or fr-fcfs (row hits first, reads before "
                     "writes; loosely timed, writes queued and drained; docs/dram.md)"));
  t.push_back(number("dram.write_drain_high", "requests", 1, 1024,
                     HSVSIM_FIELD(memory.dram.write_drain_high),
                     "queued writes of a channel that start a write drain (fr-fcfs)"));
  t.push_back(number("dram.write_drain_low", "requests", 0, 1023,
                     HSVSIM_FIELD(memory.dram.write_drain_low),
                     "queued writes at which a write drain stops (fr-fcfs)"));
  const struct {
    const char* name;
    double min, max;
    std::uint32_t DramTimings::*member;
    const char* description;
  } timings[] = {
      {"tRCD", 1, 10000, &DramTimings::tRCD, "ACT to CAS"},
      {"tCL", 1, 10000, &DramTimings::tCL, "read CAS to first data"},
      {"tCWL", 0, 10000, &DramTimings::tCWL, "write CAS to first data"},
      {"tRP", 1, 10000, &DramTimings::tRP, "PRE to ACT"},
      {"tRAS", 1, 10000, &DramTimings::tRAS, "ACT to PRE"},
      {"tWR", 0, 10000, &DramTimings::tWR, "end of write data to PRE"},
      {"tWTR", 0, 10000, &DramTimings::tWTR, "end of write data to a read CAS"},
      {"tRRD", 0, 10000, &DramTimings::tRRD, "ACT to ACT in another bank of the channel"},
      {"tFAW", 0, 10000, &DramTimings::tFAW, "window with at most four ACTs; 0 disables it"},
      {"tREFI", 0, 1000000, &DramTimings::tREFI, "refresh interval; 0 disables refresh"},
      {"tRFC", 0, 10000, &DramTimings::tRFC, "refresh duration, shorter than tREFI"},
  };
  for (const auto& timing : timings) {
    const auto member = timing.member;
    t.push_back(number(
        std::string("dram.t.") + timing.name, "cycles", timing.min, timing.max,
        [member](PipelineConfig& c) -> ParameterField { return &(c.memory.dram.t.*member); },
        timing.description));
  }
}

void addCaches(std::vector<Parameter>& t) {
  const struct {
    CacheId id;
    const char* what;
  } caches[] = {
      {CacheId::Psv, "the PSV cache of Stage 1 and Stage 2 (the paper's 2 kB)"},
      {CacheId::Z, "the Z cache of the depth pre-pass and the shadow pass"},
      {CacheId::Stencil, "the stencil cache of the shadow and lighting passes"},
  };
  for (const auto& cache : caches) {
    const CacheId id = cache.id;
    const std::string prefix = "cache." + std::string(cacheName(id)) + ".";
    auto member = [id](auto field) {
      return [id, field](PipelineConfig& c) -> ParameterField {
        return &(c.memory.caches[id].*field);
      };
    };
    t.push_back(number(prefix + "size_bytes", "bytes", 1, kMaxCacheBytes,
                       member(&CacheConfig::size_bytes),
                       std::string("capacity of ") + cache.what +
                           ": a power-of-two number of sets of ways * line_bytes"));
    t.push_back(number(prefix + "line_bytes", "bytes", 4, 4096, member(&CacheConfig::line_bytes),
                       id == CacheId::Psv
                           ? "line size; also the size of Stage 1's and Stage 2's PSV "
                             "line registers (docs/hardware.md)"
                           : "line size",
                       NumberRule::PowerOfTwo));
    t.push_back(number(prefix + "ways", "", 1, 64, member(&CacheConfig::ways),
                       "associativity (1: direct-mapped), LRU replacement"));
    t.push_back(number(prefix + "hit_cycles", "cycles", 0, 1000, member(&CacheConfig::hit_cycles),
                       "latency of each line access"));
    t.push_back(number(prefix + "clock_mhz", "MHz", 1, 10000, member(&CacheConfig::clock_mhz),
                       "the cache's clock"));
    t.push_back(
        flag(prefix + "write_back", member(&CacheConfig::write_back), "false: write-through"));
    t.push_back(flag(prefix + "write_allocate", member(&CacheConfig::write_allocate),
                     "false: write misses go to memory without allocating"));
    t.push_back(flag(prefix + "xor_sets", member(&CacheConfig::xor_sets),
                     "set index XORed with the tag's low bits; false: the line number's low "
                     "bits only"));
    t.push_back(number(prefix + "mshrs", "", 1, 256, member(&CacheConfig::mshrs),
                       "miss registers: line fills in flight (at)"));
    t.push_back(number(prefix + "write_buffer", "lines", 1, 256, member(&CacheConfig::write_buffer),
                       "write-buffer entries: write-backs in flight (at)"));
  }
}

void addMemoryMap(std::vector<Parameter>& t) {
  t.push_back(number("memory_map.psv_buffers", "", 1, 1024, HSVSIM_FIELD(memory.psv_buffers),
                     "PSV buffers in the pool"));
  t.push_back(number("memory_map.delay_stream_bytes", "bytes", 64, 4294967296.0,
                     HSVSIM_FIELD(memory.delay_stream_bytes), "size of the delay-stream ring"));
}

void addRtl(std::vector<Parameter>& t) {
  t.push_back(flag("rtl.all", HSVSIM_FIELD(rtl.all),
                   "every unit that has an RTL twin under rtl/ runs as it (docs/rtl.md)"));
  t.push_back(flag("rtl.psv_pool", HSVSIM_FIELD(rtl.psv_pool),
                   "the PSV-buffer pool and line interlock run as rtl/psv_pool.sv, Verilated "
                   "(H and H+DB)"));
  t.push_back(flag("rtl.stage2_decide", HSVSIM_FIELD(rtl.stage2_decide),
                   "Stage 2's per-pair decision and Smin / Smax encoding run as "
                   "rtl/stage2_decide.sv, Verilated, one pair a clock (H and H+DB)"));
  t.push_back(flag("rtl.delay_stream", HSVSIM_FIELD(rtl.delay_stream),
                   "the delay-stream controller (ring pointers, vertex compression, its DRAM "
                   "traffic on a valid/ready memory channel) runs as rtl/delay_stream.sv, "
                   "Verilated (H and H+DB)"));
}

#undef HSVSIM_FIELD
#undef HSVSIM_ENUM

std::vector<Parameter> makeTable() {
  std::vector<Parameter> t;
  addUnits(t);
  addDram(t);
  addCaches(t);
  addMemoryMap(t);
  addRtl(t);
  return t;
}

}  // namespace

const std::vector<Parameter>& parameterTable() {
  static const std::vector<Parameter> table = makeTable();
  return table;
}

const Parameter* findParameter(const std::string& key) {
  for (const Parameter& p : parameterTable()) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

std::optional<std::string> movedParameter(const std::string& key) {
  if (key == "stage1.tile_size") return std::string("frame.tile_size");
  if (key == "pipeline.requests_in_flight") {
    return std::string(
        "<unit>.outstanding, one per unit (z, stage1, stage2, lighting, "
        "delay_stream)");
  }
  return std::nullopt;
}

std::string formatParameterTable(bool markdown) {
  const PipelineConfig defaults;
  std::vector<std::array<std::string, 5>> rows;
  rows.push_back({"key", "default", "unit", "allowed", "description"});
  for (const Parameter& p : parameterTable()) {
    rows.push_back({p.key, valueText(p.value(defaults)), p.unit, p.allowed(), p.description});
  }
  std::string out;
  if (markdown) {
    out = "| key | default | unit | allowed | description |\n|---|---|---|---|---|\n";
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const auto& row = rows[r];
      out += "| `" + row[0] + "` | " + row[1] + " | " + row[2] + " | " + row[3] + " | " + row[4] +
             " |\n";
    }
    return out;
  }
  std::array<std::size_t, 4> width{};
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < width.size(); ++c) {
      out += row[c] + std::string(width[c] - row[c].size() + 2, ' ');
    }
    out += row[4] + "\n";
  }
  return out;
}

}  // namespace hsvsim::config
