#include "rtl/delay_stream_transactor.h"

#include <algorithm>
#include <cstring>

#include "Vdelay_stream.h"
#include "Vdelay_stream__coverage.h"
#include "Vdelay_stream__mutants.h"
#include "modules/twin_disagreement.h"
#include "modules/unit_coverage.h"
#include "rtl/byte_lanes.h"
#include "rtl/pin_coverage.h"
#include "rtl/pin_drive.h"
#include "rtl/verilator_messages.h"

namespace hsvsim::rtl {
namespace {

// The kinds on in_kind_i and rd_kind_i (rtl/delay_stream_writer.sv).
constexpr std::uint32_t kKindTriangle = 0;
constexpr std::uint32_t kKindState = 1;
constexpr std::uint32_t kKindFrame = 2;

// The blocks' state encodings (rtl/delay_stream_writer.sv, rtl/delay_stream_reader.sv).
enum WriterState : std::uint32_t { kWriterIdle, kWriterLookup, kWriterSpace, kWriterWrite };
enum ReaderState : std::uint32_t { kReaderIdle, kReaderRequest, kReaderData };

constexpr std::uint32_t kBeatBytes = 16;

std::uint32_t kindOf(modules::RingEntryKind kind) {
  switch (kind) {
    case modules::RingEntryKind::Triangle:
      return kKindTriangle;
    case modules::RingEntryKind::RenderState:
      return kKindState;
    case modules::RingEntryKind::FrameBegin:
      break;
  }
  return kKindFrame;
}

std::string hexBytes(const std::uint8_t* bytes, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += kDigits[bytes[i] >> 4];
    s += kDigits[bytes[i] & 0xF];
  }
  return s;
}

std::uint32_t log2Of(std::uint32_t power_of_two) {
  std::uint32_t bits = 0;
  while ((1u << bits) < power_of_two) ++bits;
  return bits;
}

}  // namespace

DelayStreamTransactor::DelayStreamTransactor(const sc_core::sc_module_name& name,
                                             const config::PipelineConfig& config,
                                             const modules::FrameLayout& layout,
                                             mem::ArmedFault fault, bool code_coverage)
    : DelayStreamController(name, config.delay_stream.outstanding, config.pipeline.timing),
      capacity_(layout.ringBytes()),
      outstanding_(config.delay_stream.outstanding),
      twin_encoder_(config.delay_stream.history_entries),
      dropped_(fault, modules::kDelayStreamDropsTriangle),
      duplicated_(fault, modules::kDelayStreamDuplicatesTriangle),
      clock_("clk", config.pipeline.clock_mhz),
      rst_n_("rst_n"),
      cfg_base_("cfg_base"),
      cfg_capacity_("cfg_capacity"),
      cfg_entries_("cfg_entries"),
      cfg_index_bits_("cfg_index_bits"),
      in_valid_("in_valid"),
      in_ready_("in_ready"),
      done_valid_("done_valid"),
      done_ready_("done_ready"),
      in_kind_("in_kind"),
      in_state_("in_state"),
      done_bytes_("done_bytes"),
      in_triangle_("in_triangle"),
      mw_valid_("mw_valid"),
      mw_ready_("mw_ready"),
      mw_last_("mw_last"),
      mw_addr_("mw_addr"),
      mw_bytes_("mw_bytes"),
      mw_data_("mw_data"),
      rd_valid_("rd_valid"),
      rd_ready_("rd_ready"),
      rd_fault_drop_("rd_fault_drop"),
      rd_fault_dup_("rd_fault_dup"),
      rd_kind_("rd_kind"),
      rd_bytes_("rd_bytes"),
      rsp_valid_("rsp_valid"),
      rsp_ready_("rsp_ready"),
      rsp_error_("rsp_error"),
      rsp_triangle_("rsp_triangle"),
      rsp_state_("rsp_state"),
      mr_req_valid_("mr_req_valid"),
      mr_req_ready_("mr_req_ready"),
      mr_rsp_valid_("mr_rsp_valid"),
      mr_rsp_ready_("mr_rsp_ready"),
      mr_rsp_last_("mr_rsp_last"),
      mr_req_addr_("mr_req_addr"),
      mr_req_bytes_("mr_req_bytes"),
      mr_rsp_data_("mr_rsp_data"),
      head_("head"),
      used_("used"),
      full_("full"),
      writer_state_("writer_state"),
      reader_state_("reader_state"),
      block_(fault, code_coverage, "delay_stream"),
      work_("work"),
      write_queued_("write_queued"),
      read_queued_("read_queued"),
      writes_issued_("writes_issued") {
  block_.make<Vdelay_stream, Vdelay_stream__coverage, Vdelay_stream__mutants>(
      [this](auto block) { return bindBlock(std::move(block)); });
  cfg_base_.write(layout.ringBase());
  cfg_capacity_.write(capacity_);
  cfg_entries_.write(config.delay_stream.history_entries);
  cfg_index_bits_.write(log2Of(config.delay_stream.history_entries));
  // The transactor takes every done and response at once.
  done_ready_.write(true);
  rsp_ready_.write(true);
  SC_HAS_PROCESS(DelayStreamTransactor);
  SC_THREAD(run);
  SC_THREAD(memoryWrites);
  SC_THREAD(memoryReads);
}

DelayStreamTransactor::~DelayStreamTransactor() = default;

template <class Block>
std::unique_ptr<sc_core::sc_module> DelayStreamTransactor::bindBlock(std::unique_ptr<Block> block) {
  Block& b = *block;
  b.clk_i(clock_.signal);
  b.rst_ni(rst_n_);
  b.cfg_base_i(cfg_base_);
  b.cfg_capacity_i(cfg_capacity_);
  b.cfg_entries_i(cfg_entries_);
  b.cfg_index_bits_i(cfg_index_bits_);
  b.in_valid_i(in_valid_);
  b.in_ready_o(in_ready_);
  b.in_kind_i(in_kind_);
  b.in_triangle_i(in_triangle_);
  b.in_state_i(in_state_);
  b.done_valid_o(done_valid_);
  b.done_ready_i(done_ready_);
  b.done_bytes_o(done_bytes_);
  b.mw_valid_o(mw_valid_);
  b.mw_ready_i(mw_ready_);
  b.mw_addr_o(mw_addr_);
  b.mw_bytes_o(mw_bytes_);
  b.mw_data_o(mw_data_);
  b.mw_last_o(mw_last_);
  b.rd_valid_i(rd_valid_);
  b.rd_ready_o(rd_ready_);
  b.rd_kind_i(rd_kind_);
  b.rd_bytes_i(rd_bytes_);
  b.rd_fault_drop_i(rd_fault_drop_);
  b.rd_fault_dup_i(rd_fault_dup_);
  b.rsp_valid_o(rsp_valid_);
  b.rsp_ready_i(rsp_ready_);
  b.rsp_triangle_o(rsp_triangle_);
  b.rsp_state_o(rsp_state_);
  b.rsp_error_o(rsp_error_);
  b.mr_req_valid_o(mr_req_valid_);
  b.mr_req_ready_i(mr_req_ready_);
  b.mr_req_addr_o(mr_req_addr_);
  b.mr_req_bytes_o(mr_req_bytes_);
  b.mr_rsp_valid_i(mr_rsp_valid_);
  b.mr_rsp_ready_o(mr_rsp_ready_);
  b.mr_rsp_data_i(mr_rsp_data_);
  b.mr_rsp_last_i(mr_rsp_last_);
  b.head_o(head_);
  b.used_o(used_);
  b.full_o(full_);
  b.writer_state_o(writer_state_);
  b.reader_state_o(reader_state_);
  return block;
}

void DelayStreamTransactor::run() {
  block_.startCoverage();
  clock_.reset(rst_n_);
  for (;;) {
    clock_.fall();
    checkAssertions(name(), last_rise_);
    noteFullRing();
    acceptWrite();
    acceptRead();
    const bool changed = drivePins();
    clock_.waitForRise();
    // The block's state changes only by a transfer or a busy state: with neither, and
    // inputs its last edge has seen, the clock stops until work comes.
    if (!changed && !transferDue()) {
      if (!undriven()) wait(work_ | writer.arrived() | reader.arrived());
      continue;
    }
    coverPins();
    takeWriter();
    takeReader();
    takeMemory();
    clock_.rise();
    last_rise_ = sc_core::sc_time_stamp();
  }
}

void DelayStreamTransactor::acceptWrite() {
  while (!writing_ && !writer.empty()) {
    ::tlm::tlm_generic_payload& p = writer.front();
    if (!isWriterRequest(p)) {
      writer.respond();
      continue;
    }
    auto& x = *p.get_extension<modules::DelayStreamExtension>();
    if (p.get_address() == modules::DelayStreamRegisters::kClassified) {
      entries_.markClassified(x.volume);
      reader_blocked_ = false;
      writer.respond();
      continue;
    }
    writing_ = std::move(x.entry);
    writing_->volume = x.volume;
    writing_->kind = modules::entryKindAt(p.get_address());
    expectFromTwin(p, *writing_);
    in_kind_.write(kindOf(writing_->kind));
    if (writing_->kind == modules::RingEntryKind::Triangle) {
      in_triangle_.write(
          toLanes<384>(p.get_data_ptr(), modules::DelayStreamRegisters::kTriangleBytes));
    } else {
      in_state_.write(p.get_data_ptr()[0]);
    }
    in_presented_ = true;
    write_presented_at_ = sc_core::sc_time_stamp();
  }
}

void DelayStreamTransactor::acceptRead() {
  while (!reader.empty()) {
    ::tlm::tlm_generic_payload& p = reader.front();
    if (!isReaderRequest(p)) {
      reader.respond();
      continue;
    }
    if (!request_seen_) {
      request_seen_ = true;
      request_seen_at_ = sc_core::sc_time_stamp();
    }
    auto& x = *p.get_extension<modules::DelayStreamExtension>();
    if (!answers_.empty() && answers_.front().entry.volume == x.volume) {
      answerFromBlock(p, x);
      continue;
    }
    // An entry in flight may be the volume's; the policy decides once it is in.
    if (!readerIdle() || reader_blocked_) break;
    if (entries_.skipFrameBegins() > 0) {
      presentFrameBegin();
      return;
    }
    if (!decideForRequest(p, x)) break;
  }
  readAhead();
}

bool DelayStreamTransactor::readerIdle() const {
  return read_phase_ == ReadPhase::Idle && reader_state_.read() == kReaderIdle;
}

void DelayStreamTransactor::presentFrameBegin() {
  read_kind_ = kKindFrame;
  read_phase_ = ReadPhase::Reset;
}

bool DelayStreamTransactor::decideForRequest(::tlm::tlm_generic_payload& p,
                                             modules::DelayStreamExtension& x) {
  switch (entries_.next(x.volume, full_.read())) {
    case modules::RingEntries::Next::Wait:
      reader_blocked_ = true;
      return false;
    case modules::RingEntries::Next::VolumeEnd:
      x.volume_end = true;
      x.classified = true;
      x.length = 0;
      p.set_response_status(::tlm::TLM_OK_RESPONSE);
      reader.respond();
      request_seen_ = false;
      return true;
    case modules::RingEntries::Next::Entry:
      break;
  }
  presentEntry();
  return false;
}

void DelayStreamTransactor::readAhead() {
  if (!answers_.empty() || !readerIdle()) return;
  if (entries_.skipFrameBegins() > 0) {
    presentFrameBegin();
  } else if (entries_.frontGoesOut()) {
    presentEntry();
  }
}

void DelayStreamTransactor::presentEntry() {
  reading_ = entries_.take();
  read_kind_ = kindOf(reading_.kind);
  read_bytes_ = reading_.bytes;
  const bool triangle = reading_.kind == modules::RingEntryKind::Triangle;
  read_drop_ = triangle && dropped_.fire();
  read_dup_ = triangle && !read_drop_ && duplicated_.fire();
  read_phase_ = ReadPhase::Presented;
}

void DelayStreamTransactor::answerFromBlock(::tlm::tlm_generic_payload& p,
                                            modules::DelayStreamExtension& x) {
  Answer a = std::move(answers_.front());
  answers_.pop_front();
  std::memcpy(p.get_data_ptr(), a.data.data(), a.length);
  p.set_response_status(a.error ? ::tlm::TLM_GENERIC_ERROR_RESPONSE : ::tlm::TLM_OK_RESPONSE);
  x.length = a.length;
  // As the TLM unit answers: the classification as it is now.
  x.classified = entries_.isClassified(x.volume);
  x.volume_end = false;
  x.entry = std::move(a.entry);
  reader.respond();
  // The next request is decided afresh.
  request_seen_ = false;
  reader_blocked_ = false;
  read_time_ += sc_core::sc_time_stamp() - request_seen_at_;
}

bool DelayStreamTransactor::drivePins() {
  bool changed = drive(in_valid_, in_presented_);
  const bool reading = read_phase_ == ReadPhase::Reset || read_phase_ == ReadPhase::Presented;
  changed |= drive(rd_valid_, reading);
  if (reading) {
    changed |= drive(rd_kind_, read_kind_);
    changed |= drive(rd_bytes_, read_phase_ == ReadPhase::Reset ? 0u : read_bytes_);
    changed |= drive(rd_fault_drop_, read_phase_ == ReadPhase::Presented && read_drop_);
    changed |= drive(rd_fault_dup_, read_phase_ == ReadPhase::Presented && read_dup_);
  }
  changed |= drive(mw_ready_, writes_.size() < outstanding_);
  changed |= drive(mr_req_ready_, !read_);
  const bool beat = read_ && read_->arrived;
  changed |= drive(mr_rsp_valid_, beat);
  if (beat) {
    const std::size_t from = std::size_t{kBeatBytes} * read_->beat;
    const std::size_t n = std::min<std::size_t>(kBeatBytes, read_->data.size() - from);
    changed |= drive(mr_rsp_data_, toLanes<128>(read_->data.data() + from, n));
    changed |= drive(mr_rsp_last_, from + n == read_->data.size());
  }
  return changed;
}

bool DelayStreamTransactor::transferDue() const {
  if ((in_valid_.read() && in_ready_.read()) || done_valid_.read() || rsp_valid_.read() ||
      (rd_valid_.read() && rd_ready_.read())) {
    return true;
  }
  // The writer is busy unless it waits for space or for the memory to take a beat.
  const std::uint32_t w = writer_state_.read();
  const bool writer_busy = w == kWriterLookup || (w == kWriterSpace && !full_.read()) ||
                           (w == kWriterWrite && mw_ready_.read());
  // The reader likewise, unless it waits for the memory.
  const std::uint32_t r = reader_state_.read();
  const bool reader_busy = (r == kReaderRequest && mr_req_ready_.read()) ||
                           (r == kReaderData && mr_rsp_valid_.read()) || r > kReaderData;
  // A request it dropped (the dropping fault) is noticed at an edge.
  return writer_busy || reader_busy || (read_phase_ == ReadPhase::Awaiting && r == kReaderIdle);
}

bool DelayStreamTransactor::undriven() const {
  if (!writing_ && !writer.empty()) return true;
  if (read_phase_ == ReadPhase::Idle && !reader_blocked_ && !reader.empty()) return true;
  if (answers_.empty() && read_phase_ == ReadPhase::Idle && entries_.frontGoesOut()) return true;
  return mw_ready_.read() != (writes_.size() < outstanding_) || mr_req_ready_.read() != !read_ ||
         mr_rsp_valid_.read() != (read_ && read_->arrived);
}

void DelayStreamTransactor::noteFullRing() {
  if (!full_.read() || full_counted_) return;
  // The ring is full: the reader may now start on a volume that is not yet classified.
  full_counted_ = true;
  reader_blocked_ = false;
  ++counts_.full_waits;
  modules::unitCoverage().delay_stream.sample(0);
}

void DelayStreamTransactor::expectFromTwin(const ::tlm::tlm_generic_payload& p,
                                           const modules::RingEntry& entry) {
  twin_entry_.clear();
  if (!modules::encodeRingEntry(twin_encoder_, entry.kind, p.get_data_ptr(), &twin_entry_)) {
    twin_entry_.clear();
  }
  if (entry.kind == modules::RingEntryKind::FrameBegin) {
    std::memcpy(&frame_, p.get_data_ptr(), sizeof frame_);
  }
  twin_where_ = "ring entry " + std::to_string(entries_written_++) + " (frame " +
                std::to_string(frame_) + ", volume " +
                (entry.volume ? std::to_string(entry.volume->prepared.id) : std::string("-")) +
                (entry.kind == modules::RingEntryKind::Triangle
                     ? ", triangle " + std::to_string(entry.triangle)
                     : std::string(entry.kind == modules::RingEntryKind::RenderState
                                       ? ", its render state"
                                       : ", the frame's begin")) +
                ")";
}

void DelayStreamTransactor::checkPieceAgainstTwin() {
  if (twin_writes_.empty()) {
    modules::reportTwinDisagreement(
        name(), "ring entry " + std::to_string(entries_written_) + ", before it is taken",
        "a write of " + std::to_string(piece_.data.size()) + " bytes", "none");
    return;
  }
  TwinWrite& w = twin_writes_.front();
  const std::size_t n = piece_.data.size();
  if (w.checked + n > w.bytes.size() ||
      !std::equal(piece_.data.begin(), piece_.data.end(), w.bytes.begin() + w.checked)) {
    modules::reportTwinDisagreement(
        name(),
        w.where + ", its bytes " + std::to_string(w.checked) + ".." +
            std::to_string(w.checked + n - 1),
        hexBytes(piece_.data.data(), n),
        hexBytes(w.bytes.data() + w.checked, std::min(n, w.bytes.size() - w.checked)));
  }
  w.checked += n;
  if (w.checked >= w.bytes.size()) twin_writes_.pop_front();
}

void DelayStreamTransactor::coverPins() {
  const RtlPinCoverage& c = rtlPinCoverage();
  mem::Coverpoint& channel = c.stream_channel;
  const std::uint64_t ring_end = cfg_base_.read() + capacity_;
  if (writer_state_.read() == kWriterSpace && full_.read()) {
    channel.sample(kChannelEntryWaitsForSpace);
  }
  if (mw_valid_.read()) {
    if (!mw_ready_.read()) {
      channel.sample(kChannelWriteBeatWaitsForMemory);
    } else if (mw_last_.read() && mw_addr_.read() + mw_bytes_.read() == ring_end) {
      channel.sample(kChannelWritePieceEndsAtRingEnd);
    }
  }
  if (rd_valid_.read()) {
    if (!rd_ready_.read() && reader_state_.read() == kReaderIdle) {
      channel.sample(kChannelReadWaitsForWrittenBytes);
    } else if (rd_ready_.read() && rd_kind_.read() == kKindFrame) {
      channel.sample(kChannelReaderHistoryReset);
    }
  }
  if (mr_req_valid_.read() && mr_req_ready_.read() &&
      mr_req_addr_.read() + mr_req_bytes_.read() == ring_end) {
    channel.sample(kChannelReadPieceEndsAtRingEnd);
  }
  if (rsp_valid_.read() && rsp_error_.read()) channel.sample(kChannelErrorResponse);
  if (!done_valid_.read() || !writing_) return;
  const std::uint32_t bytes = done_bytes_.read();
  switch (writing_->kind) {
    case modules::RingEntryKind::Triangle:
      // The header is under a beat: each vertex not found takes 16 bytes.
      c.stream_entry.sample(kEntryTriangle0Hits + 3 - std::min<std::uint32_t>(3, bytes / 16));
      break;
    case modules::RingEntryKind::RenderState:
      c.stream_entry.sample(bytes > 0 ? kEntryRenderState : kEntryRepeatedRenderState);
      break;
    case modules::RingEntryKind::FrameBegin:
      c.stream_entry.sample(kEntryFrameBegin);
      break;
  }
}

void DelayStreamTransactor::takeWriter() {
  if (in_valid_.read() && in_ready_.read()) in_presented_ = false;
  if (!done_valid_.read()) return;
  const std::uint32_t bytes = done_bytes_.read();
  if (bytes != twin_entry_.size()) {
    modules::reportTwinDisagreement(name(), twin_where_, std::to_string(bytes) + " bytes",
                                    std::to_string(twin_entry_.size()) + " bytes");
  }
  if (bytes > 0) twin_writes_.push_back({std::move(twin_entry_), 0, twin_where_});
  auto& x = *writer.front().get_extension<modules::DelayStreamExtension>();
  x.length = bytes;
  if (writing_->kind == modules::RingEntryKind::FrameBegin || bytes > 0) {
    writing_->bytes = bytes;
    entries_.push(std::move(*writing_));
    reader_blocked_ = false;
    counts_.bytes_written += bytes;
  }
  writing_.reset();
  full_counted_ = false;
  write_time_ += sc_core::sc_time_stamp() - write_presented_at_;
  writer.respond();
}

void DelayStreamTransactor::takeReader() {
  counts_.max_used = std::max(counts_.max_used, used_.read());
  if (read_phase_ == ReadPhase::Awaiting && reader_state_.read() == kReaderIdle &&
      !rsp_valid_.read()) {
    // The block went back to idle without an answer: the request is asked again.
    read_phase_ = ReadPhase::Idle;
  }
  if (rd_valid_.read() && rd_ready_.read()) {
    if (read_phase_ == ReadPhase::Reset) {
      read_phase_ = ReadPhase::Idle;
    } else {
      read_phase_ = ReadPhase::Awaiting;
      counts_.bytes_read += read_bytes_;
    }
  }
  if (!rsp_valid_.read()) return;
  // An entry asked for, or the block's repeat of the last one (the duplicating fault).
  Answer a{reading_, {}, 0, rsp_error_.read()};
  if (reading_.kind == modules::RingEntryKind::Triangle) {
    fromLanes<384>(rsp_triangle_.read(), a.data.data(), a.data.size());
    a.length = modules::DelayStreamRegisters::kTriangleBytes;
  } else {
    const std::uint32_t word = rsp_state_.read();
    std::memcpy(a.data.data(), &word, sizeof word);
    a.length = modules::DelayStreamRegisters::kWordBytes;
  }
  checkAnswerAgainstTwin(a);
  answers_.push_back(std::move(a));
  read_phase_ = ReadPhase::Idle;
}

void DelayStreamTransactor::checkAnswerAgainstTwin(const Answer& a) {
  const std::uint64_t entry = entries_read_++;
  const modules::RingEntry& e = a.entry;
  if (e.kind != modules::RingEntryKind::Triangle || !e.volume || !e.volume->source) return;
  const std::size_t n = modules::DelayStreamRegisters::kTriangleBytes;
  if (!a.error && modules::isSentTriangle(*e.volume, e.triangle, a.data.data(), n)) return;
  const auto* expected =
      reinterpret_cast<const std::uint8_t*>(e.volume->source->triangles[e.triangle].v.data());
  modules::reportTwinDisagreement(
      name(),
      "the reader's answer " + std::to_string(entry) + " (volume " +
          std::to_string(e.volume->prepared.id) + ", triangle " + std::to_string(e.triangle) + ")",
      a.error ? std::string("an error response") : hexBytes(a.data.data(), n),
      hexBytes(expected, n));
}

void DelayStreamTransactor::takeMemory() {
  if (mw_valid_.read() && mw_ready_.read()) {
    const std::uint32_t bytes = mw_bytes_.read();
    if (piece_.data.empty()) piece_.address = mw_addr_.read();
    const std::size_t from = piece_.data.size();
    const std::size_t n = std::min<std::size_t>(kBeatBytes, bytes - from);
    piece_.data.resize(from + n);
    fromLanes<128>(mw_data_.read(), piece_.data.data() + from, n);
    if (mw_last_.read()) {
      checkPieceAgainstTwin();
      writes_.push_back(std::move(piece_));
      piece_ = {};
      write_queued_.notify(sc_core::SC_ZERO_TIME);
    }
  }
  if (mr_req_valid_.read() && mr_req_ready_.read()) {
    read_ = MemoryRead{mr_req_addr_.read(), std::vector<std::uint8_t>(mr_req_bytes_.read())};
    read_queued_.notify(sc_core::SC_ZERO_TIME);
  }
  if (mr_rsp_valid_.read() && mr_rsp_ready_.read()) {
    if (mr_rsp_last_.read()) {
      read_.reset();
    } else {
      ++read_->beat;
    }
  }
}

void DelayStreamTransactor::memoryWrites() {
  for (;;) {
    while (writes_.empty()) wait(write_queued_);
    const MemoryWrite& w = writes_.front();
    const sc_core::sc_time t =
        write_port.write(mem::TrafficClass::DelayStream, w.address, w.data.data(),
                         static_cast<std::uint32_t>(w.data.size()), sc_core::SC_ZERO_TIME);
    writes_.pop_front();
    writes_issued_.notify(sc_core::SC_ZERO_TIME);
    work_.notify(sc_core::SC_ZERO_TIME);
    if (t > sc_core::SC_ZERO_TIME) wait(t);
  }
}

void DelayStreamTransactor::memoryReads() {
  for (;;) {
    while (!read_ || read_->arrived) wait(read_queued_);
    // A read goes out after every write before it, so that it sees their bytes.
    while (!writes_.empty()) wait(writes_issued_);
    MemoryRead& r = *read_;
    const sc_core::sc_time t =
        read_port.read(mem::TrafficClass::DelayStream, r.address, r.data.data(),
                       static_cast<std::uint32_t>(r.data.size()), sc_core::SC_ZERO_TIME);
    if (t > sc_core::SC_ZERO_TIME) wait(t);
    r.arrived = true;
    work_.notify(sc_core::SC_ZERO_TIME);
  }
}

void DelayStreamTransactor::traceSignals(sc_core::sc_trace_file* file,
                                         const std::string& scope) const {
  const std::string p = scope + ".";
  sc_core::sc_trace(file, clock_.signal, p + "clk");
  sc_core::sc_trace(file, rst_n_, p + "rst_n");
  sc_core::sc_trace(file, head_, p + "head");
  sc_core::sc_trace(file, used_, p + "used");
  sc_core::sc_trace(file, full_, p + "full");
  sc_core::sc_trace(file, writer_state_, p + "writer_state");
  sc_core::sc_trace(file, reader_state_, p + "reader_state");
  sc_core::sc_trace(file, in_valid_, p + "in_valid");
  sc_core::sc_trace(file, in_ready_, p + "in_ready");
  sc_core::sc_trace(file, in_kind_, p + "in_kind");
  sc_core::sc_trace(file, done_valid_, p + "done_valid");
  sc_core::sc_trace(file, done_bytes_, p + "done_bytes");
  sc_core::sc_trace(file, mw_valid_, p + "mw_valid");
  sc_core::sc_trace(file, mw_ready_, p + "mw_ready");
  sc_core::sc_trace(file, mw_addr_, p + "mw_addr");
  sc_core::sc_trace(file, mw_bytes_, p + "mw_bytes");
  sc_core::sc_trace(file, mw_data_, p + "mw_data");
  sc_core::sc_trace(file, mw_last_, p + "mw_last");
  sc_core::sc_trace(file, rd_valid_, p + "rd_valid");
  sc_core::sc_trace(file, rd_ready_, p + "rd_ready");
  sc_core::sc_trace(file, rd_kind_, p + "rd_kind");
  sc_core::sc_trace(file, rd_bytes_, p + "rd_bytes");
  sc_core::sc_trace(file, rd_fault_drop_, p + "rd_fault_drop");
  sc_core::sc_trace(file, rd_fault_dup_, p + "rd_fault_dup");
  sc_core::sc_trace(file, rsp_valid_, p + "rsp_valid");
  sc_core::sc_trace(file, rsp_error_, p + "rsp_error");
  sc_core::sc_trace(file, rsp_state_, p + "rsp_state");
  sc_core::sc_trace(file, mr_req_valid_, p + "mr_req_valid");
  sc_core::sc_trace(file, mr_req_ready_, p + "mr_req_ready");
  sc_core::sc_trace(file, mr_req_addr_, p + "mr_req_addr");
  sc_core::sc_trace(file, mr_req_bytes_, p + "mr_req_bytes");
  sc_core::sc_trace(file, mr_rsp_valid_, p + "mr_rsp_valid");
  sc_core::sc_trace(file, mr_rsp_data_, p + "mr_rsp_data");
  sc_core::sc_trace(file, mr_rsp_last_, p + "mr_rsp_last");
}

std::vector<mem::Statistic> DelayStreamTransactor::statistics() const {
  std::vector<mem::Statistic> s = statisticsOf(capacity_, counts_, entries_);
  s.push_back({"entry_write_time", "ns",
               "RTL: time from Stage 1's entries on the block's pins to their done (the TLM "
               "unit answers at once)",
               write_time_.to_seconds() * 1e9});
  s.push_back({"entry_read_time", "ns",
               "RTL: time from Stage 2's requests on the block's pins to their entries (the "
               "TLM unit answers after the memory's read)",
               read_time_.to_seconds() * 1e9});
  return s;
}

void DelayStreamTransactor::closeFrame() {
  counts_ = {};
  counts_.max_used = used_.read();
  entries_.closeFrame();
  write_time_ = read_time_ = sc_core::SC_ZERO_TIME;
}

}  // namespace hsvsim::rtl
