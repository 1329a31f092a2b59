#pragma once
// The trace behind one tile or address range (`--trace-tile X,Y`, `--trace-address A..B`,
// docs/verification.md "Tracing a tile"): every transaction whose bytes overlap a traced
// range, from the units' memory ports and at the DRAM, and every (triangle, tile) pair the
// units processed for the traced tile, as CSV rows. The session owns the trace and hands it
// to the pipelines of a run (modules/debug_hooks.h), which share it (the unit names tell
// them apart); without one, each hook costs a branch.
// A trace of any length takes bounded memory: rows past kRowsInMemory are sorted and spilled
// to files in the temporary directory, and merged back in time order when written.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsvsim::mem {

struct TraceRange {
  std::uint64_t begin = 0, end = 0;  // [begin, end)
};

struct TraceTransaction {
  double time_ns = 0;  // the request's issue
  std::string unit, socket;
  bool write = false;
  std::uint64_t address = 0;
  std::uint32_t length = 0;
  std::string traffic;
  std::optional<double> latency_ns;  // issue to response, where the hook sees both
  std::string outcome;               // "hit", "miss" through a cache; empty otherwise
};

struct TracePair {
  double time_ns = 0;
  std::string unit, event;  // "stage1", "boundary"
  std::uint32_t volume = 0, triangle = 0;
};

class TransactionTrace {
 public:
  // Arms the trace for the tile (grid index) and the address ranges the pipelines add.
  void armTile(std::int32_t tile) {
    tile_ = tile;
    armed_ = true;
  }
  void addRange(TraceRange range) {
    ranges_.push_back(range);
    armed_ = true;
  }
  bool armed() const { return armed_; }
  std::optional<std::int32_t> tile() const { return tile_; }
  bool tracesTile(std::int32_t tile) const { return armed_ && tile_ && *tile_ == tile; }
  bool covers(std::uint64_t address, std::uint64_t length) const {
    if (!armed_) return false;
    for (const TraceRange& r : ranges_) {
      if (address < r.end && address + length > r.begin) return true;
    }
    return false;
  }

  // Rows held in memory before they are spilled: about 30 MB.
  static constexpr std::size_t kRowsInMemory = 1 << 18;

  TransactionTrace() = default;
  ~TransactionTrace();  // removes the spilled files
  TransactionTrace(const TransactionTrace&) = delete;
  TransactionTrace& operator=(const TransactionTrace&) = delete;

  // Throw std::runtime_error when rows cannot be spilled (the temporary directory is full).
  void record(const TraceTransaction& t);
  void record(const TracePair& p);
  // The rows in time order (ties in the order recorded), with a header line, handed to
  // `sink` a line at a time.
  void writeCsv(const std::function<void(std::string_view)>& sink);

 private:
  struct Row {
    double time_ns;
    std::string text;
  };
  void add(double time_ns, std::string text);
  void sortRows();  // by time, ties in the order recorded
  void spill();

  bool armed_ = false;
  std::optional<std::int32_t> tile_;
  std::vector<TraceRange> ranges_;
  std::vector<Row> rows_;
  std::vector<std::string> spilled_;  // files of rows, each in time order, in record order
};

}  // namespace hsvsim::mem
