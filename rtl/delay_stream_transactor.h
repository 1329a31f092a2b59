#pragma once
// The delay-stream controller as RTL (rtl/delay_stream.sv, Verilated) behind the TLM unit's
// interface (modules/delay_stream_controller.h), for rtl.delay_stream (docs/rtl.md). The
// transactor turns each writer transaction into an entry on the block's in_* pins and its
// done_* transfer back into the response; it keeps the ring's entries beside the ring
// (RingEntries, as the TLM unit does) and, by the same policy, asks the block's reader for
// the oldest entry and turns its rsp_* transfer into the reader's response. The block's
// memory channels become TLM transactions on the unit's two ports: a write piece once its
// last beat is in, a read request at once, its data returned 16 bytes a beat. A failed
// assertion in the block stops the run with the block, the time and its message.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <systemc>

#include "config/pipeline_config.h"
#include "golden/delay_stream_encoder.h"
#include "modules/delay_stream_controller.h"
#include "modules/frame_layout.h"
#include "modules/ring_entries.h"
#include "rtl/block_build.h"
#include "rtl/gated_clock.h"
#include "tlm/fault.h"

namespace hsvsim::rtl {

class DelayStreamTransactor : public modules::DelayStreamController {
 public:
  // `fault`: the run's armed fault, on the block's pins, or one of its mutations (its
  // mutants run); `code_coverage`: run the block Verilated with coverage (rtl/block_build.h).
  DelayStreamTransactor(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
                        const modules::FrameLayout& layout, mem::ArmedFault fault = nullptr,
                        bool code_coverage = false);
  ~DelayStreamTransactor() override;

  std::uint64_t occupancy() const override { return used_.read(); }
  void traceSignals(sc_core::sc_trace_file* file, const std::string& scope) const override;
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  // The reader's side of the transactor.
  enum class ReadPhase {
    Idle,       // no request of the transactor's in the block
    Reset,      // a frame begin on the rd_* pins
    Presented,  // an entry's request on the rd_* pins
    Awaiting,   // the block has the request; its response is due
  };
  struct MemoryWrite {
    std::uint64_t address = 0;
    std::vector<std::uint8_t> data;
  };
  struct MemoryRead {
    std::uint64_t address = 0;
    std::vector<std::uint8_t> data;
    bool arrived = false;  // the data is in: its beats go on the mr_rsp_* pins
    std::uint32_t beat = 0;
  };

  void run();
  void memoryWrites();
  void memoryReads();
  // Takes the next writer and reader requests into the transactor's state.
  void acceptWrite();
  void acceptRead();
  bool readerIdle() const;
  void presentFrameBegin();
  // The reader's policy on Stage 2's request, with no entry of the block's waiting: false
  // when the request stays (it waits, or an entry is asked of the block for it).
  bool decideForRequest(::tlm::tlm_generic_payload& p, modules::DelayStreamExtension& x);
  // Asks the block for the oldest entry ahead of Stage 2, once it is sure to go out.
  void readAhead();
  void presentEntry();
  void answerFromBlock(::tlm::tlm_generic_payload& p, modules::DelayStreamExtension& x);
  // Drives the pins from the state at a falling edge; true when a pin changed.
  bool drivePins();
  // Just before a rising edge: whether the block's state changes at it.
  bool transferDue() const;
  // Whether work came that is not on the pins yet.
  bool undriven() const;
  // At a falling edge: the writer waits for space (the reader's policy changes).
  void noteFullRing();
  // The TLM twin's compression of the writer's entry: what the block must write for it.
  void expectFromTwin(const ::tlm::tlm_generic_payload& p, const modules::RingEntry& entry);
  // A write piece the block finished, against the twin's bytes.
  void checkPieceAgainstTwin();
  void takeWriter();
  void takeReader();
  void takeMemory();

  std::uint64_t capacity_;
  std::uint32_t outstanding_;
  // The TLM twin's arithmetic beside the block (modules/twin_disagreement.h): the entry the
  // block is writing, and the bytes of entries done whose beats are still to come.
  golden::DelayStreamEncoder twin_encoder_;
  std::vector<std::uint8_t> twin_entry_;
  std::string twin_where_;
  struct TwinWrite {
    std::vector<std::uint8_t> bytes;
    std::size_t checked;
    std::string where;
  };
  std::deque<TwinWrite> twin_writes_;
  std::uint64_t entries_written_ = 0;
  std::uint32_t frame_ = 0;
  mem::FaultTrigger dropped_, duplicated_;
  GatedClock clock_;
  sc_core::sc_signal<bool> rst_n_;
  sc_core::sc_signal<std::uint64_t> cfg_base_, cfg_capacity_;
  sc_core::sc_signal<std::uint32_t> cfg_entries_, cfg_index_bits_;
  // The writer's channels.
  sc_core::sc_signal<bool> in_valid_, in_ready_, done_valid_, done_ready_;
  sc_core::sc_signal<std::uint32_t> in_kind_, in_state_, done_bytes_;
  sc_core::sc_signal<sc_dt::sc_bv<384>> in_triangle_;
  sc_core::sc_signal<bool> mw_valid_, mw_ready_, mw_last_;
  sc_core::sc_signal<std::uint64_t> mw_addr_;
  sc_core::sc_signal<std::uint32_t> mw_bytes_;
  sc_core::sc_signal<sc_dt::sc_bv<128>> mw_data_;
  // The reader's channels.
  sc_core::sc_signal<bool> rd_valid_, rd_ready_, rd_fault_drop_, rd_fault_dup_;
  sc_core::sc_signal<std::uint32_t> rd_kind_, rd_bytes_;
  sc_core::sc_signal<bool> rsp_valid_, rsp_ready_, rsp_error_;
  sc_core::sc_signal<sc_dt::sc_bv<384>> rsp_triangle_;
  sc_core::sc_signal<std::uint32_t> rsp_state_;
  sc_core::sc_signal<bool> mr_req_valid_, mr_req_ready_, mr_rsp_valid_, mr_rsp_ready_, mr_rsp_last_;
  sc_core::sc_signal<std::uint64_t> mr_req_addr_;
  sc_core::sc_signal<std::uint32_t> mr_req_bytes_;
  sc_core::sc_signal<sc_dt::sc_bv<128>> mr_rsp_data_;
  // The state registers the block shows.
  sc_core::sc_signal<std::uint64_t> head_, used_;
  sc_core::sc_signal<bool> full_;
  sc_core::sc_signal<std::uint32_t> writer_state_, reader_state_;
  // The block in the build rtl/block_build.h names, its pins bound to the signals above.
  template <class Block>
  std::unique_ptr<sc_core::sc_module> bindBlock(std::unique_ptr<Block> block);
  BlockBuild block_;
  // Samples rtl/pin_coverage.h's delay-stream points on the pins of the coming rising edge.
  void coverPins();

  sc_core::sc_event work_, write_queued_, read_queued_, writes_issued_;
  sc_core::sc_time last_rise_;
  modules::RingEntries entries_;
  modules::DelayStreamCounts counts_;
  // This frame's time from a writer's entry on the pins to its done, and from a reader's
  // request on the pins to its response (RTL-only statistics).
  sc_core::sc_time write_time_, read_time_, write_presented_at_;
  // The writer's entry from its request to the block's done transfer.
  std::optional<modules::RingEntry> writing_;
  bool in_presented_ = false, full_counted_ = false;
  // The reader's.
  ReadPhase read_phase_ = ReadPhase::Idle;
  bool reader_blocked_ = false;  // the policy gave nothing for the reader's request
  std::uint32_t read_kind_ = 0, read_bytes_ = 0;
  bool read_drop_ = false, read_dup_ = false;
  modules::RingEntry reading_;  // the entry the block reads
  // The block's entries, in the ring's order, until Stage 2 asks for them.
  struct Answer {
    modules::RingEntry entry;
    std::array<std::uint8_t, modules::DelayStreamRegisters::kTriangleBytes> data;
    std::uint32_t length;
    bool error;
  };
  std::deque<Answer> answers_;
  // The twin check of an answer: a triangle's bytes are the ones Stage 1 wrote.
  void checkAnswerAgainstTwin(const Answer& a);
  std::uint64_t entries_read_ = 0;
  bool request_seen_ = false;  // Stage 2's request at the front, since request_seen_at_
  sc_core::sc_time request_seen_at_;
  // The memory channels.
  MemoryWrite piece_;               // the write piece whose beats are coming in
  std::deque<MemoryWrite> writes_;  // pieces complete, to be issued in order
  std::optional<MemoryRead> read_;
};

}  // namespace hsvsim::rtl
