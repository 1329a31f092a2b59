#pragma once
// Stage 1's and Stage 2's port to the PSV cache: one access moves a whole cache line of
// entries (64 bytes by default: 32 tiles, two clear blocks of 8x8 tiles) into a line
// register, which the unit works on while the low-resolution rasterizer stays within the
// line. A changed line is written back when the rasterizer leaves it, and the units flush
// it before anything can wait, so the other stage (which shares a PSV buffer with this one
// when the delay stream overflows) always finds the entries in the cache. Lines never
// straddle two PSV buffers: buffers are aligned to mem::kRegionAlignment (4096 bytes), the
// largest line a cache accepts. The units' ideal counters still count one access per
// (triangle, tile) pair.
//
// Read-ahead (Stage 1, stage1.prefetch_lines): a unit that knows the lines it will use
// plans them in order, and up to `window` of them are loaded into registers of their own
// ahead of their use; a planned line is taken when the rasterizer reaches it. The unit
// plans only lines that nothing but this buffer changes before their use, and uses every
// planned line before it flushes.
//
// The other stage can run between this buffer's load and its write-back (approximately
// timed, a load waits for its data; loosely timed, a memory call past the quantum gives the
// other processes their turn), and change the line: an interlock (PsvPool's line interlock)
// holds the line from the load (or its read-ahead) to the write-back, as the hardware's
// comparator on the two stages' line addresses would.

#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hsvsim::modules {

class PsvLineBuffer {
 public:
  // Moves `length` bytes between `data` and memory at `address`: a load when write is false.
  using Transfer = std::function<void(bool write, std::uint64_t address, std::uint8_t* data,
                                      std::uint32_t length)>;
  // A load issued ahead of its use, returning a token for its FinishLoad, which waits for
  // the data.
  using StartLoad =
      std::function<std::uint64_t(std::uint64_t address, std::uint8_t* data, std::uint32_t length)>;
  using FinishLoad = std::function<void(std::uint64_t token)>;

  // Waits until this stage holds the lines first..last (line addresses); lets them go.
  using Hold = std::function<void(std::uint64_t first, std::uint64_t last)>;
  using Release = std::function<void(std::uint64_t first, std::uint64_t last)>;

  // line_bytes: the PSV cache's line size, a power of two.
  PsvLineBuffer(std::uint32_t line_bytes, Transfer transfer)
      : data_(line_bytes), transfer_(std::move(transfer)) {}

  void setInterlock(Hold hold, Release release) {
    hold_ = std::move(hold);
    release_ = std::move(release);
  }
  // window: lines loaded ahead of the one in use; 0 loads a line when it is reached.
  void setReadAhead(std::uint32_t window, StartLoad start, FinishLoad finish) {
    window_ = window;
    start_ = std::move(start);
    finish_ = std::move(finish);
  }

  std::uint64_t lineOf(std::uint64_t address) const {
    return address & ~std::uint64_t{data_.size() - 1};
  }
  // Plans come in runs, each used up before the next begins: startRun, then plan the
  // line of each entry the unit will use, in order. A run whose first line is the line in
  // use starts with that line's register; otherwise the line in use is written back first,
  // as the unit has left it. A line planned right after itself is planned once; within a
  // run a line is planned at most once but for those repeats, as a second copy would miss
  // the changes made in the first.
  void startRun() {
    if (!planned_.empty() || !ahead_.empty()) {
      throw std::logic_error("PsvLineBuffer: a run started before the last was used up");
    }
    run_open_ = first_of_run_ = true;
  }
  // The unit will use the line of `address` next: its load may go out now.
  void plan(std::uint64_t address) {
    if (!run_open_) throw std::logic_error("PsvLineBuffer: plan() outside a run");
    if (window_ == 0) return;
    const std::uint64_t line = lineOf(address);
    if (first_of_run_) {
      first_of_run_ = false;
      if (valid_ && line == line_) return;
      writeBack();
    } else if (line == lastInOrder()) {
      return;
    } else if (valid_ && line == line_) {
      throw std::logic_error("PsvLineBuffer: a line planned again while in use");
    }
    planned_.push_back(line);
    issueAhead();
  }

  // The entry at address, loading its line first (after writing back a changed one).
  std::uint8_t* entry(std::uint64_t address) {
    const std::uint64_t line = lineOf(address);
    if (!valid_ || line != line_) {
      writeBack();
      if (!ahead_.empty() && ahead_.front().line == line) {
        takeAhead();
      } else if (!ahead_.empty()) {
        throw std::logic_error("PsvLineBuffer: a line used out of its planned order");
      } else {
        if (hold_) hold_(line, line);
        transfer_(false, line, data_.data(), static_cast<std::uint32_t>(data_.size()));
      }
      line_ = line;
      valid_ = true;
    }
    return data_.data() + (address - line);
  }
  void markChanged() { changed_ = true; }
  // Writes `length` bytes at `address` past the register (a clear block), holding the
  // lines they cover meanwhile; the register is flushed first, as it may hold them.
  void writePast(std::uint64_t address, std::uint8_t* data, std::uint32_t length) {
    flush();
    const std::uint64_t first = lineOf(address), last = lineOf(address + length - 1);
    if (hold_) hold_(first, last);
    transfer_(true, address, data, length);
    if (release_) release_(first, last);
  }
  // Writes back the line if it changed, and forgets it. Every planned line must have
  // been used; the run ends.
  void flush() {
    if (!ahead_.empty()) throw std::logic_error("PsvLineBuffer: flushed with planned lines unused");
    writeBack();
    run_open_ = false;
  }

 private:
  struct Ahead {
    std::uint64_t line;
    std::uint64_t token;
    std::vector<std::uint8_t> data;
  };

  // The last line of the current run (its first is the line in use when the queues are empty).
  std::uint64_t lastInOrder() const {
    return !planned_.empty() ? planned_.back() : !ahead_.empty() ? ahead_.back().line : line_;
  }
  void writeBack() {
    if (valid_ && changed_) {
      transfer_(true, line_, data_.data(), static_cast<std::uint32_t>(data_.size()));
    }
    if (valid_ && release_) release_(line_, line_);
    valid_ = changed_ = false;
  }
  // Loads planned lines while fewer than `window` are ahead.
  void issueAhead() {
    while (ahead_.size() < window_ && !planned_.empty()) {
      const std::uint64_t line = planned_.front();
      planned_.pop_front();
      if (hold_) hold_(line, line);
      std::vector<std::uint8_t> data;
      if (!spare_.empty()) {
        data = std::move(spare_.back());
        spare_.pop_back();
      }
      data.resize(data_.size());
      const std::uint64_t token =
          start_(line, data.data(), static_cast<std::uint32_t>(data.size()));
      ahead_.push_back({line, token, std::move(data)});
    }
  }
  // Makes the oldest line loaded ahead the one in use, once its data is there.
  void takeAhead() {
    Ahead a = std::move(ahead_.front());
    ahead_.pop_front();
    finish_(a.token);
    std::swap(data_, a.data);
    spare_.push_back(std::move(a.data));
    issueAhead();
  }

  std::uint64_t line_ = 0;
  bool valid_ = false, changed_ = false;
  bool run_open_ = false, first_of_run_ = false;
  std::vector<std::uint8_t> data_;
  Transfer transfer_;
  Hold hold_;
  Release release_;
  std::uint32_t window_ = 0;
  StartLoad start_;
  FinishLoad finish_;
  std::deque<std::uint64_t> planned_;  // not yet loading, in the order of use
  std::deque<Ahead> ahead_;            // loading or loaded, in the order of use
  std::vector<std::vector<std::uint8_t>> spare_;
};

}  // namespace hsvsim::modules
