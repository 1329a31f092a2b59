#include "tlm/transaction_trace.h"

#include <algorithm>
#include <cstdio>

namespace hsvsim::mem {
namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

}  // namespace

void TransactionTrace::record(const TraceTransaction& t) {
  char address[24];
  std::snprintf(address, sizeof address, "0x%llx", static_cast<unsigned long long>(t.address));
  rows_.push_back({t.time_ns, number(t.time_ns) + "," + t.unit + "," + t.socket + "," +
                                  (t.write ? "write" : "read") + "," + address + "," +
                                  std::to_string(t.length) + "," + t.traffic + "," +
                                  (t.latency_ns ? number(*t.latency_ns) : "") + "," + t.outcome +
                                  ",,,"});
}

void TransactionTrace::record(const TracePair& p) {
  rows_.push_back({p.time_ns, number(p.time_ns) + "," + p.unit + ",,pair,,,,,," +
                                  std::to_string(p.volume) + "," + std::to_string(p.triangle) +
                                  "," + p.event});
}

std::string TransactionTrace::csv() const {
  std::vector<const Row*> order;
  order.reserve(rows_.size());
  for (const Row& r : rows_) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(),
                   [](const Row* a, const Row* b) { return a->time_ns < b->time_ns; });
  std::string out =
      "time_ns,unit,socket,command,address,length,traffic_class,latency_ns,outcome,volume,"
      "triangle,event\n";
  for (const Row* r : order) out += r->text + "\n";
  return out;
}

TransactionTrace& transactionTrace() {
  static TransactionTrace trace;
  return trace;
}

}  // namespace hsvsim::mem
