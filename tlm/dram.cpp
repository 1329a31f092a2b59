#include "tlm/dram.h"

#include <algorithm>
#include <cmath>

#include "tlm/payload_checks.h"
#include "tlm/traffic_extension.h"
#include "tlm/traffic_statistics.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::mem {

Dram::Dram(const sc_core::sc_module_name& name, const config::DramConfig& config,
           config::TimingMode mode, ArmedFault fault)
    : sc_core::sc_module(name),
      target_socket("target_socket"),
      config_(config),
      timing_(config, mode == config::TimingMode::ApproximatelyTimed),
      memory_(config.capacity_bytes),
      lost_write_(fault, kDramLosesWrite),
      decide_("decide"),
      completions_(this, &Dram::respond),
      responses_(
          [this](::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase, sc_core::sc_time& delay) {
            return target_socket->nb_transport_bw(p, phase, delay);
          }) {
  target_socket.register_b_transport(this, &Dram::b_transport);
  target_socket.register_transport_dbg(this, &Dram::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &Dram::get_direct_mem_ptr);
  if (mode == config::TimingMode::ApproximatelyTimed) {
    controller_ = std::make_unique<DramController>(timing_, config_);
    target_socket.register_nb_transport_fw(this, &Dram::nb_transport_fw);
    SC_HAS_PROCESS(Dram);
    SC_METHOD(schedule);
    sensitive << decide_;
    dont_initialize();
  } else if (config_.scheduler == config::DramScheduler::FrFcfs) {
    write_queue_ = std::make_unique<DramWriteQueue>(timing_, config_);
  }
}

sc_core::sc_time Dram::cyclesToTime(std::uint64_t cycles) const {
  return sc_core::sc_time(static_cast<double>(cycles) * config_.clockPeriodPs(), sc_core::SC_PS);
}

std::uint64_t Dram::cycleAt(const sc_core::sc_time& t) const {
  // Within half a picosecond of a clock edge counts as on it: times this target annotated
  // are cycle counts rounded to the picosecond.
  const double cycles = std::ceil((t.to_seconds() * 1e12 - 0.5) / config_.clockPeriodPs());
  return cycles <= 0.0 ? 0 : static_cast<std::uint64_t>(cycles);
}

bool Dram::accept(::tlm::tlm_generic_payload& p) {
  const std::uint64_t address = p.get_address();
  const std::uint64_t length = p.get_data_length();
  PayloadCheck check = checkPayloadShape(p);
  if (!check.reason &&
      (address >= config_.capacity_bytes || length > config_.capacity_bytes - address)) {
    check = {::tlm::TLM_ADDRESS_ERROR_RESPONSE, "address range outside the DRAM"};
  }
  if (!check.reason) return true;
  ++refusals_;
  refuse(name(), p, check);
  return false;
}

void Dram::copyData(::tlm::tlm_generic_payload& p) {
  if (p.is_read()) {
    memory_.read(p.get_address(), p.get_data_ptr(), p.get_data_length());
  } else if (!lost_write_.fire()) {
    memory_.write(p.get_address(), p.get_data_ptr(), p.get_data_length());
  }
}

void Dram::traceRequest(const ::tlm::tlm_generic_payload& p, const sc_core::sc_time& arrival,
                        const std::optional<sc_core::sc_time>& done) const {
  if (!trace_ || !trace_->covers(p.get_address(), p.get_data_length())) return;
  TransactionTrace& t = *trace_;
  const auto* e = p.get_extension<TrafficExtension>();
  std::optional<double> latency;
  if (done) latency = (*done - arrival).to_seconds() * 1e9;
  t.record(TraceTransaction{arrival.to_seconds() * 1e9, e ? e->requester : "", name(), p.is_write(),
                            p.get_address(), p.get_data_length(),
                            std::string(trafficClassName(trafficClassOf(p))), latency, ""});
}

void Dram::count(const ::tlm::tlm_generic_payload& p) {
  const std::size_t c = static_cast<std::size_t>(trafficClassOf(p));
  (p.is_read() ? bytes_read_ : bytes_written_)[c] += p.get_data_length();
}

void Dram::b_transport(::tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  if (!accept(p)) return;
  copyData(p);
  count(p);
  const sc_core::sc_time& now = sc_core::sc_time_stamp();
  const std::uint64_t arrival = cycleAt(now + delay);
  const std::uint64_t done =
      write_queue_ && p.is_write()
          ? write_queue_->post(arrival, p.get_address(), p.get_data_length())
          : timing_.access(arrival, p.get_address(), p.get_data_length(), p.is_write());
  traceRequest(p, now + delay, cyclesToTime(done));
  delay = cyclesToTime(done) - now;
  p.set_dmi_allowed(true);
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
}

::tlm::tlm_sync_enum Dram::nb_transport_fw(::tlm::tlm_generic_payload& p, ::tlm::tlm_phase& phase,
                                           sc_core::sc_time& delay) {
  if (!beginsRequest(name(), responses_, p, phase, waiting_ != nullptr))
    return ::tlm::TLM_COMPLETED;
  if (!accept(p)) return ::tlm::TLM_COMPLETED;  // early completion with the error response
  const std::uint64_t arrival = cycleAt(sc_core::sc_time_stamp() + delay);
  if (!controller_->hasRoom(p.get_address(), p.get_data_length())) {
    // Back-pressure: END_REQ once a queue entry frees.
    ++requests_delayed_;
    waiting_ = &p;
    waiting_arrival_ = arrival;
    return ::tlm::TLM_ACCEPTED;
  }
  take(p, arrival);
  phase = ::tlm::END_REQ;
  delay = sc_core::SC_ZERO_TIME;
  return ::tlm::TLM_UPDATED;
}

void Dram::take(::tlm::tlm_generic_payload& p, std::uint64_t arrival) {
  copyData(p);
  count(p);
  traceRequest(p, cyclesToTime(arrival), std::nullopt);
  controller_->enqueue(&p, p.get_address(), p.get_data_length(), p.is_write(), arrival);
  const sc_core::sc_time at = cyclesToTime(arrival), &now = sc_core::sc_time_stamp();
  decide_.notify(at > now ? at - now : sc_core::SC_ZERO_TIME);
}

void Dram::schedule() {
  const sc_core::sc_time& now = sc_core::sc_time_stamp();
  const std::uint64_t cycle = cycleAt(now);
  if (cyclesToTime(cycle) > now) {
    decide_.notify(cyclesToTime(cycle) - now);  // decisions are made on clock edges
    return;
  }
  for (const DramController::Completion& c : controller_->dispatch(cycle)) {
    auto* p = static_cast<::tlm::tlm_generic_payload*>(c.tag);
    p->set_response_status(::tlm::TLM_OK_RESPONSE);
    ::tlm::tlm_phase phase = ::tlm::BEGIN_RESP;
    completions_.notify(*p, phase, cyclesToTime(c.done) - now);
  }
  if (waiting_ && controller_->hasRoom(waiting_->get_address(), waiting_->get_data_length())) {
    ::tlm::tlm_generic_payload& p = *waiting_;
    waiting_ = nullptr;
    take(p, std::max(waiting_arrival_, cycle));
    ::tlm::tlm_phase phase = ::tlm::END_REQ;
    sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
    target_socket->nb_transport_bw(p, phase, zero);
  }
  if (const auto next = controller_->nextDecision(cycle)) {
    decide_.notify(cyclesToTime(*next) - now);
  }
}

void Dram::respond(::tlm::tlm_generic_payload& p, const ::tlm::tlm_phase&) {
  responses_.send(p);
}

unsigned int Dram::transport_dbg(::tlm::tlm_generic_payload& p) {
  if (!accept(p)) return 0;
  copyData(p);
  p.set_response_status(::tlm::TLM_OK_RESPONSE);
  return p.get_data_length();
}

bool Dram::get_direct_mem_ptr(::tlm::tlm_generic_payload& p, ::tlm::tlm_dmi& dmi) {
  const std::uint64_t address = p.get_address();
  if (address >= config_.capacity_bytes) return false;
  // One page of the sparse store is contiguous host memory.
  const std::uint64_t start = address - address % SparseMemory::kPageBytes;
  dmi.set_dmi_ptr(memory_.page(start));
  dmi.set_start_address(start);
  dmi.set_end_address(start + SparseMemory::kPageBytes - 1);
  dmi.allow_read_write();
  // A row-miss access: the latency an access through DMI stands for.
  dmi.set_read_latency(cyclesToTime(config_.t.tRCD + config_.t.tCL + config_.burstCycles()));
  dmi.set_write_latency(cyclesToTime(config_.t.tRCD + config_.t.tCWL + config_.burstCycles()));
  return true;
}

std::vector<Statistic> Dram::statistics() const {
  std::vector<Statistic> out;
  appendTrafficBytes(out, bytes_read_, bytes_written_, "bytes read", "bytes written");
  std::uint64_t total = 0;
  for (std::size_t c = 0; c < kTrafficClassCount; ++c) total += bytes_read_[c] + bytes_written_[c];
  const DramChannelStats t = timing_.totals();
  out.push_back({"bytes", "bytes", "bytes read and written, every traffic class",
                 static_cast<double>(total)});
  out.push_back(
      {"row_hits", "bursts", "bursts served from an open row", static_cast<double>(t.row_hits)});
  out.push_back({"row_misses", "bursts", "bursts that activated a row in an idle bank",
                 static_cast<double>(t.row_misses)});
  out.push_back({"row_conflicts", "bursts", "bursts that closed another open row first",
                 static_cast<double>(t.row_conflicts)});
  out.push_back({"refreshes", "count", "refresh operations, summed over channels",
                 static_cast<double>(t.refreshes)});
  const double busy_s = cyclesToTime(t.data_busy_cycles).to_seconds();
  out.push_back({"data_bus_busy", "s", "data-bus busy time summed over channels", busy_s});
  const DramTimingModel::Occupancy& o = timing_.occupancy();
  out.push_back({"request_time", "s", "time requests spent in the DRAM, summed over requests",
                 cyclesToTime(o.residence_cycles).to_seconds()});
  out.push_back({"contention_time", "s",
                 "of request_time: waiting behind other requests (banks, bus, refresh, the "
                 "controller's queue)",
                 cyclesToTime(o.contention_cycles).to_seconds()});
  out.push_back({"bandwidth_peak", "bytes/s", "peak bandwidth of all channels",
                 config_.peakBytesPerSecond(), StatisticKind::Constant});
  out.push_back({"refusals", "count", "transactions refused with an error response",
                 static_cast<double>(refusals_)});
  if (controller_) {
    out.push_back({"requests_delayed", "count",
                   "requests whose END_REQ waited for room in a channel queue",
                   static_cast<double>(requests_delayed_)});
    out.push_back({"parts_reordered", "count",
                   "request parts the scheduler served before an "
                   "older one of their channel",
                   static_cast<double>(controller_->reordered())});
  }
  if (controller_ || write_queue_) {
    const std::uint64_t drains = controller_ ? controller_->drains() : write_queue_->drains();
    out.push_back({"write_drains", "count", "write drains the scheduler started",
                   static_cast<double>(drains)});
  }
  return out;
}

void Dram::closeFrame() {
  for (std::size_t c = 0; c < kTrafficClassCount; ++c) {
    earlier_read_[c] += bytes_read_[c];
    earlier_written_[c] += bytes_written_[c];
  }
  bytes_read_ = {};
  bytes_written_ = {};
  refusals_ = requests_delayed_ = 0;
  timing_.closeFrame();
  if (controller_) controller_->closeFrame();
  if (write_queue_) write_queue_->closeFrame();
}

sc_core::sc_time Dram::drainWrites(const sc_core::sc_time& at) {
  if (!write_queue_) return at;
  return std::max(at, cyclesToTime(write_queue_->drainAll(cycleAt(at))));
}

void Dram::releaseMemory() {
  memory_ = SparseMemory(config_.capacity_bytes);
  target_socket->invalidate_direct_mem_ptr(0, ~sc_dt::uint64{0});
}

}  // namespace hsvsim::mem
