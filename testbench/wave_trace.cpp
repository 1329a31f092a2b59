#include "testbench/wave_trace.h"

#include <sysc/tracing/sc_tracing_ids.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "stimuli/output_file.h"

namespace hsvsim::testbench {

sc_core::sc_time parseTime(const std::string& text, const std::string& option) {
  static const std::pair<const char*, sc_core::sc_time_unit> kUnits[] = {{"ps", sc_core::SC_PS},
                                                                         {"ns", sc_core::SC_NS},
                                                                         {"us", sc_core::SC_US},
                                                                         {"ms", sc_core::SC_MS},
                                                                         {"s", sc_core::SC_SEC}};
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = text.substr(used);
  if (used == 0 || !(value >= 0) || value > 1e12) {
    throw std::invalid_argument(option + ": '" + text + "' is not a time");
  }
  if (unit.empty() && value == 0) return sc_core::SC_ZERO_TIME;
  for (const auto& [name, u] : kUnits) {
    if (unit == name) return sc_core::sc_time(value, u);
  }
  throw std::invalid_argument(option + ": '" + text + "' needs a unit (ps, ns, us, ms, s)");
}

std::string traceScratchPath(const std::string& path) {
  if (!stimuli::isSpecialOutputPath(path)) return path + ".partial";
  return (std::filesystem::temp_directory_path() / ("hsvsim-trace-" + std::to_string(::getpid())))
      .string();
}

TimeWindow parseTimeWindow(const std::string& text) {
  const auto dots = text.find("..");
  if (dots == std::string::npos) {
    throw std::invalid_argument("--vcd-window '" + text + "': expected T0..T1");
  }
  const std::string option = "--vcd-window '" + text + "'";
  TimeWindow w{parseTime(text.substr(0, dots), option), parseTime(text.substr(dots + 2), option)};
  if (w.end < w.begin) {
    throw std::invalid_argument("--vcd-window '" + text + "': T1 is before T0");
  }
  return w;
}

template <typename T>
void WaveTrace::probe(std::deque<Probe<T>>& probes, const std::string& name,
                      std::function<T()> source, int width) {
  probes.push_back({std::move(source), T{}});
  probes.back().value = probes.back().source();
  sc_core::sc_trace(file_, probes.back().value, name, width);
}

WaveTrace::WaveTrace(const sc_core::sc_module_name& name, std::string path,
                     const std::vector<modules::Pipeline*>& pipelines,
                     std::optional<TimeWindow> window, const sc_core::sc_time& sample,
                     std::function<bool()> finished, const sc_core::sc_event& done)
    : sc_core::sc_module(name),
      path_(std::move(path)),
      partial_(traceScratchPath(path_)),
      window_(std::move(window)),
      sample_(sample),
      finished_(std::move(finished)),
      done_(done) {
  file_ = sc_core::sc_create_vcd_trace_file(partial_.c_str());
  if (!file_) throw std::runtime_error(path_ + ": cannot create the trace file");
  // The unit is chosen here, not defaulted: SystemC's note saying so would land on stdout,
  // which carries the report.
  sc_core::sc_report_handler::set_actions(sc_core::SC_ID_TRACING_TIMESCALE_UNIT_,
                                          sc_core::SC_DO_NOTHING);
  file_->set_time_unit(1.0, sc_core::SC_PS);
  for (modules::Pipeline* p : pipelines) {
    const std::string key(golden::algorithmKey(p->algorithm()));
    for (const modules::Unit* u : p->units()) {
      const modules::UnitActivity* a = &u->activity();
      probe<unsigned char>(
          states_, key + "." + u->basename() + ".state", [a] { return a->stateCode(); }, 2);
      socketProbes(key + "." + u->basename() + ".memory", u->memory_port);
    }
    if (const modules::DelayStreamController* ds = p->delayStream()) {
      socketProbes(key + ".delay_stream.write_port", ds->write_port);
      socketProbes(key + ".delay_stream.read_port", ds->read_port);
    }
    auto counter = [&](const std::string& n, std::function<std::uint64_t()> f) {
      probe<std::uint64_t>(counters_, key + "." + n, std::move(f), 64);
    };
    if (const modules::Stage1* s1 = p->stage1()) {
      probe<int>(
          ints_, key + ".stage1.volume", [s1] { return s1->currentVolume(); }, 32);
      counter("stage1.tiles_boundary", [s1] { return s1->tilesBoundary(); });
      counter("stage1.tiles_lit", [s1] { return s1->tilesLit(); });
      counter("stage1.tiles_shadow", [s1] { return s1->tilesShadow(); });
      const modules::DelayStreamController* ds = p->delayStream();
      counter("delay_stream.occupancy", [ds] { return ds->occupancy(); });
      const modules::PsvBufferPool* pool = p->psvPool();
      counter("psv_pool.locked", [pool] { return pool->locked(); });
      pool->traceSignals(file_, key + ".psv_pool.rtl");
      ds->traceSignals(file_, key + ".delay_stream.rtl");
      if (const modules::TileDecider* d = p->tileDecider()) {
        d->traceSignals(file_, key + ".stage2_decide.rtl");
      }
    }
    const modules::Stage2* s2 = &p->stage2();
    probe<int>(
        ints_, key + ".stage2.volume", [s2] { return s2->currentVolume(); }, 32);
    counter("stage2.fs_skipped", [s2] { return s2->tilesFsSkipped(); });
    modules::MemorySystem& m = p->memory();
    for (const mem::Cache* c : {&m.zCache(), &m.stencilCache(), &m.psvCache()}) {
      const std::string scope = std::string(c->basename()) + ".";
      counter(scope + "read_hits", [c] { return c->runStats().read_hits; });
      counter(scope + "read_misses", [c] { return c->runStats().read_misses; });
      counter(scope + "write_hits", [c] { return c->runStats().write_hits; });
      counter(scope + "write_misses", [c] { return c->runStats().write_misses; });
    }
    const mem::Dram* dram = &m.dram();
    for (std::size_t c = 0; c < mem::kTrafficClassCount; ++c) {
      const auto cls = static_cast<mem::TrafficClass>(c);
      const std::string cls_name(mem::trafficClassName(cls));
      counter("dram.bytes_read." + cls_name, [dram, cls] { return dram->runBytesRead(cls); });
      counter("dram.bytes_written." + cls_name, [dram, cls] { return dram->runBytesWritten(cls); });
    }
    counter("dram.row_hits", [dram] { return dram->timing().runTotals().row_hits; });
    counter("dram.row_misses", [dram] { return dram->timing().runTotals().row_misses; });
    counter("dram.row_conflicts", [dram] { return dram->timing().runTotals().row_conflicts; });
  }
  SC_HAS_PROCESS(WaveTrace);
  SC_THREAD(run);
}

void WaveTrace::socketProbes(const std::string& scope, const modules::MemoryPort& port) {
  const modules::MemoryPort* m = &port;
  probe<int>(
      ints_, scope + ".in_flight", [m] { return static_cast<int>(m->requestsInFlight()); }, 32);
  probe<std::uint64_t>(
      counters_, scope + ".last_address", [m] { return m->lastAddress(); }, 64);
}

void WaveTrace::sampleAll() {
  for (auto& p : states_) p.value = p.source();
  for (auto& p : ints_) p.value = p.source();
  for (auto& p : counters_) p.value = p.source();
}

void WaveTrace::run() {
  while (!finished_()) {
    sampleAll();
    wait(sample_, done_);
  }
  sampleAll();
}

WaveTrace::~WaveTrace() {
  if (file_) {
    sc_core::sc_close_vcd_trace_file(file_);
    std::remove((partial_ + ".vcd").c_str());
  }
}

void WaveTrace::finish(const std::optional<TimeWindow>& window) {
  if (window) window_ = window;
  sc_core::sc_close_vcd_trace_file(file_);
  file_ = nullptr;
  const std::string traced = partial_ + ".vcd";
  std::ifstream in(traced);
  if (!in) throw std::runtime_error(path_ + ": the trace was not written");
  std::stringstream all;
  all << in.rdbuf();
  in.close();
  std::remove(traced.c_str());
  // No wall-clock date in the file: the same run gives the same waves.
  std::string vcd = all.str();
  if (vcd.compare(0, 5, "$date") == 0) {
    const auto end = vcd.find("$end");
    if (end != std::string::npos) vcd.erase(0, vcd.find_first_not_of("\n ", end + 4));
  }
  stimuli::writeFileAtomically(path_, window_ ? cropVcd(vcd, *window_) : vcd);
}

std::string cropVcd(const std::string& vcd, const TimeWindow& window) {
  const auto definitions = vcd.find("$enddefinitions");
  const auto header_end =
      definitions == std::string::npos ? std::string::npos : vcd.find("$end", definitions + 15);
  if (header_end == std::string::npos) throw std::runtime_error("VCD without $enddefinitions");
  std::string out = vcd.substr(0, header_end + 4) + "\n";
  // The timescale: "$timescale\n     1 ps\n$end" as SystemC writes it.
  double unit_ps = 1;
  if (const auto ts = vcd.find("$timescale"); ts != std::string::npos) {
    std::istringstream t(vcd.substr(ts + 10, 40));
    double n;
    std::string u;
    t >> n >> u;
    const std::map<std::string, double> scale = {{"fs", 1e-3}, {"ps", 1},   {"ns", 1e3},
                                                 {"us", 1e6},  {"ms", 1e9}, {"s", 1e12}};
    if (scale.count(u)) unit_ps = n * scale.at(u);
  }
  const double begin = window.begin.to_seconds() * 1e12 / unit_ps;
  const double end = window.end.to_seconds() * 1e12 / unit_ps;
  std::istringstream body(vcd.substr(header_end + 4));
  // Values up to the window's start make its initial dump; changes after it follow.
  std::map<std::string, std::string> current;  // identifier -> its last value change
  std::vector<std::string> order;
  bool started = false;
  auto dumpStart = [&] {
    out += "#" + std::to_string(static_cast<std::uint64_t>(begin)) + "\n$dumpvars\n";
    for (const std::string& id : order) out += current[id] + "\n";
    out += "$end\n";
    started = true;
  };
  auto identifier = [](const std::string& change) {
    if (change[0] == 'b' || change[0] == 'r') return change.substr(change.find(' ') + 1);
    return change.substr(1);
  };
  std::string line;
  bool in_comment = false;
  while (std::getline(body, line)) {
    if (in_comment) {
      in_comment = line.find("$end") == std::string::npos;
      continue;
    }
    if (line.compare(0, 8, "$comment") == 0) {
      in_comment = line.find("$end") == std::string::npos;
      continue;
    }
    if (line.empty() || line[0] == '$') continue;
    if (line[0] == '#') {
      const double now = std::stod(line.substr(1));
      if (now > end) break;
      if (!started && now > begin) dumpStart();
      if (started) out += line + "\n";
      continue;
    }
    if (started) {
      out += line + "\n";
      continue;
    }
    const std::string id = identifier(line);
    if (!current.count(id)) order.push_back(id);
    current[id] = line;
  }
  if (!started) dumpStart();
  return out;
}

}  // namespace hsvsim::testbench
