#include "tlm/transaction_trace.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <queue>
#include <stdexcept>

namespace hsvsim::mem {
namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

// A row's time as 16 hex digits of its bits: for times >= 0 the digits sort as the times do,
// exactly, so spilled rows merge back in the order the rows in memory sort.
std::string timeKey(double time_ns) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &time_ns, sizeof bits);
  char key[17];
  std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(bits));
  return key;
}

constexpr std::size_t kKeyLength = 16;

}  // namespace

TransactionTrace::~TransactionTrace() {
  std::error_code ignored;
  for (const std::string& f : spilled_) std::filesystem::remove(f, ignored);
}

void TransactionTrace::add(double time_ns, std::string text) {
  rows_.push_back({time_ns, std::move(text)});
  if (rows_.size() >= kRowsInMemory) spill();
}

void TransactionTrace::sortRows() {
  std::stable_sort(rows_.begin(), rows_.end(),
                   [](const Row& a, const Row& b) { return a.time_ns < b.time_ns; });
}

void TransactionTrace::spill() {
  sortRows();
  const std::string file =
      (std::filesystem::temp_directory_path() /
       ("hsvsim_trace_" + std::to_string(::getpid()) + "_" + std::to_string(spilled_.size())))
          .string();
  spilled_.push_back(file);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  for (const Row& r : rows_) out << timeKey(r.time_ns) << r.text << '\n';
  out.flush();
  if (!out) throw std::runtime_error(file + ": the trace cannot be spilled here");
  rows_.clear();
}

void TransactionTrace::record(const TraceTransaction& t) {
  char address[24];
  std::snprintf(address, sizeof address, "0x%llx", static_cast<unsigned long long>(t.address));
  add(t.time_ns, number(t.time_ns) + "," + t.unit + "," + t.socket + "," +
                     (t.write ? "write" : "read") + "," + address + "," + std::to_string(t.length) +
                     "," + t.traffic + "," + (t.latency_ns ? number(*t.latency_ns) : "") + "," +
                     t.outcome + ",,,");
}

void TransactionTrace::record(const TracePair& p) {
  add(p.time_ns, number(p.time_ns) + "," + p.unit + ",,pair,,,,,," + std::to_string(p.volume) +
                     "," + std::to_string(p.triangle) + "," + p.event);
}

void TransactionTrace::writeCsv(const std::function<void(std::string_view)>& sink) {
  sink(
      "time_ns,unit,socket,command,address,length,traffic_class,latency_ns,outcome,volume,"
      "triangle,event\n");
  if (spilled_.empty()) {  // it all fits in memory: no file to merge
    sortRows();
    for (const Row& r : rows_) {
      sink(r.text);
      sink("\n");
    }
    return;
  }
  if (!rows_.empty()) spill();
  // A k-way merge of the spilled files; on equal times the earlier file, recorded first, wins.
  std::vector<std::ifstream> files;
  files.reserve(spilled_.size());
  for (const std::string& f : spilled_) files.emplace_back(f, std::ios::binary);
  std::vector<std::string> heads(files.size());
  using Entry = std::pair<std::string, std::size_t>;  // (time key, file)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> next;
  auto advance = [&](std::size_t i) {
    if (std::getline(files[i], heads[i])) next.emplace(heads[i].substr(0, kKeyLength), i);
  };
  for (std::size_t i = 0; i < files.size(); ++i) advance(i);
  while (!next.empty()) {
    const std::size_t i = next.top().second;
    next.pop();
    sink(std::string_view(heads[i]).substr(kKeyLength));
    sink("\n");
    advance(i);
  }
}

}  // namespace hsvsim::mem
