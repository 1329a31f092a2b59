// The delay-stream controller as RTL (rtl/delay_stream.sv) behind its transactor, driven by
// the TLM unit's scripts (tests/support/ring_bench.h); beside the TLM unit on the same
// random entries: the same ring bytes, lengths, triangles and statistics, for every history
// size, with each of the unit's faults; and the block's assertions, provoked on its pins.

#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "Vdelay_stream.h"
#include "Vdelay_stream__mutants.h"
#include "modules/rtl_mutations.h"
#include "rtl/delay_stream_transactor.h"
#include "rtl/verilator_messages.h"
#include "stimuli/split_mix.h"
#include "support/pin_bench.h"
#include "support/ring_bench.h"
#include "support/systemc_test_main.h"

namespace hsvsim::rtl {
namespace {

using modules::DelayStreamController;
using modules::FrameLayout;

std::unique_ptr<DelayStreamController> rtlStream(const config::PipelineConfig& c,
                                                 const FrameLayout& layout) {
  return std::make_unique<DelayStreamTransactor>("delay_stream", c, layout);
}

TEST(DelayStreamRtl, EntriesComeBackInOrderAcrossTheRingEnd) {
  test::entriesComeBackInOrderAcrossTheRingEnd("lt", rtlStream);
}

TEST(DelayStreamRtl, EntriesComeBackInOrderAcrossTheRingEndApproximatelyTimed) {
  test::entriesComeBackInOrderAcrossTheRingEnd("at", rtlStream);
}

TEST(DelayStreamRtl, EntriesWaitForTheClassification) {
  test::entriesWaitForTheClassification("lt", rtlStream);
}

TEST(DelayStreamRtl, EntriesWaitForTheClassificationApproximatelyTimed) {
  test::entriesWaitForTheClassification("at", rtlStream);
}

// What one twin made of a script of random entries.
struct RingOutcome {
  std::vector<std::uint32_t> written;              // bytes each entry took in the ring
  std::vector<std::vector<std::uint8_t>> entries;  // what the reader got, in order
  std::vector<std::uint8_t> ring;                  // the ring's bytes at the end
  double full_waits = 0, started_early = 0;
};

// 60 triangles drawn from 10 vertices (so that the history hits), a render state every 20,
// a frame begin after 30, into a ring of 300 bytes that fills; then read back.
class RandomEntries {
 public:
  RandomEntries(test::RingBench& bench, RingOutcome& out) : out_(out) {
    stimuli::SplitMix rng(7);
    std::vector<glm::vec4> vertices;
    vertices.reserve(10);
    for (int i = 0; i < 10; ++i) {
      vertices.emplace_back(static_cast<float>(rng.next() % 100), static_cast<float>(i), 0.5F,
                            1.0F);
    }
    for (int i = 0; i < 60; ++i) {
      golden::ClipTriangle t;
      for (auto& v : t.v) v = vertices[rng.next() % vertices.size()];
      triangles_.push_back(t);
    }
    bench.write_script = [this](test::RingBench& b) { write(b); };
    bench.read_script = [this](test::RingBench& b) { read(b); };
  }

 private:
  void write(test::RingBench& b) {
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      if (i % 20 == 0) {
        const auto method =
            i % 40 == 0 ? golden::StencilMethod::ZFail : golden::StencilMethod::ZPass;
        out_.written.push_back(b.writeRenderState(method));
      }
      if (i == 30) {
        out_.written.push_back(
            b.writeRegister(modules::DelayStreamRegisters::kFrameBegin, {0, 0, 0, 0}));
      }
      out_.written.push_back(b.writeRegister(modules::DelayStreamRegisters::kEntry,
                                             test::bytesOf(triangles_[i]),
                                             static_cast<std::uint32_t>(i)));
    }
    b.writeClassified();
  }
  void read(test::RingBench& b) {
    std::vector<std::uint8_t> bytes;
    while (!b.readEntry(bytes).volume_end) out_.entries.push_back(bytes);
    out_.ring.resize(b.config.memory.delay_stream_bytes);
    b.stream.read_port.peek(b.layout.ringBase(), out_.ring.data(),
                            static_cast<std::uint32_t>(out_.ring.size()));
    out_.full_waits = b.statistic("full_waits");
    out_.started_early = b.statistic("volumes_started_early");
  }

  RingOutcome& out_;
  std::vector<golden::ClipTriangle> triangles_;
};

// Both twins on the same random entries: identical in everything the reader and the ring
// show.
void expectTwinsAgree(const char* timing, std::uint32_t history, mem::ArmedFault fault) {
  config::PipelineConfig c = test::configWithRing(timing, 300);
  c.delay_stream.history_entries = history;
  RingOutcome tlm, rtl;
  test::RingBench on_tlm("on_tlm", c, [fault](const auto& cc, const auto& layout) {
    return test::tlmStream(cc, layout, fault);
  });
  test::RingBench on_rtl("on_rtl", c, [fault](const auto& cc, const auto& layout) {
    return std::make_unique<DelayStreamTransactor>("delay_stream", cc, layout, fault);
  });
  RandomEntries tlm_script(on_tlm, tlm), rtl_script(on_rtl, rtl);
  sc_core::sc_start();
  ASSERT_TRUE(on_rtl.reader_done);
  ASSERT_TRUE(on_tlm.reader_done);
  EXPECT_EQ(rtl.written, tlm.written);
  EXPECT_EQ(rtl.entries, tlm.entries);
  EXPECT_EQ(rtl.ring, tlm.ring);
  EXPECT_EQ(rtl.full_waits > 0, tlm.full_waits > 0);
  EXPECT_GT(tlm.full_waits, 0) << "the ring never filled: the script tests less than it says";
  EXPECT_EQ(rtl.started_early, tlm.started_early);
  EXPECT_EQ(on_rtl.memory.dram().bytesWritten(mem::TrafficClass::DelayStream),
            on_tlm.memory.dram().bytesWritten(mem::TrafficClass::DelayStream));
}

TEST(DelayStreamRtl, TheRingHoldsTheTlmUnitsBytesWithTwoHistoryEntries) {
  expectTwinsAgree("lt", 2, nullptr);
}

TEST(DelayStreamRtl, TheRingHoldsTheTlmUnitsBytesWithEightHistoryEntries) {
  expectTwinsAgree("lt", 8, nullptr);
}

TEST(DelayStreamRtl, TheRingHoldsTheTlmUnitsBytesWith256HistoryEntries) {
  expectTwinsAgree("lt", 256, nullptr);
}

TEST(DelayStreamRtl, TheRingHoldsTheTlmUnitsBytesApproximatelyTimed) {
  expectTwinsAgree("at", 16, nullptr);
}

// The unit's faults live in the RTL (its rd_fault_* pins): the same triangles lost or
// repeated as in the TLM unit.
TEST(DelayStreamRtl, TheDroppingFaultLosesTheTlmUnitsTriangles) {
  expectTwinsAgree("lt", 16, &modules::kDelayStreamDropsTriangle);
}

TEST(DelayStreamRtl, TheDuplicatingFaultRepeatsTheTlmUnitsTriangles) {
  expectTwinsAgree("lt", 16, &modules::kDelayStreamDuplicatesTriangle);
}

// The block alone on pins a test drives (tests/support/pin_bench.h): as designed, or its
// mutants with `mutation` acting.
template <class Block>
class PinBench : public test::PinBenchClock {
 public:
  sc_core::sc_signal<std::uint64_t> cfg_base{"cfg_base"}, cfg_capacity{"cfg_capacity"};
  sc_core::sc_signal<std::uint32_t> cfg_entries{"cfg_entries"}, cfg_index_bits{"cfg_index_bits"};
  sc_core::sc_signal<bool> in_valid{"in_valid"}, in_ready{"in_ready"}, done_valid{"done_valid"},
      done_ready{"done_ready"};
  sc_core::sc_signal<std::uint32_t> in_kind{"in_kind"}, in_state{"in_state"},
      done_bytes{"done_bytes"};
  sc_core::sc_signal<sc_dt::sc_bv<384>> in_triangle{"in_triangle"};
  sc_core::sc_signal<bool> mw_valid{"mw_valid"}, mw_ready{"mw_ready"}, mw_last{"mw_last"};
  sc_core::sc_signal<std::uint64_t> mw_addr{"mw_addr"};
  sc_core::sc_signal<std::uint32_t> mw_bytes{"mw_bytes"};
  sc_core::sc_signal<sc_dt::sc_bv<128>> mw_data{"mw_data"};
  sc_core::sc_signal<bool> rd_valid{"rd_valid"}, rd_ready{"rd_ready"},
      rd_fault_drop{"rd_fault_drop"}, rd_fault_dup{"rd_fault_dup"};
  sc_core::sc_signal<std::uint32_t> rd_kind{"rd_kind"}, rd_bytes{"rd_bytes"};
  sc_core::sc_signal<bool> rsp_valid{"rsp_valid"}, rsp_ready{"rsp_ready"}, rsp_error{"rsp_error"};
  sc_core::sc_signal<sc_dt::sc_bv<384>> rsp_triangle{"rsp_triangle"};
  sc_core::sc_signal<std::uint32_t> rsp_state{"rsp_state"};
  sc_core::sc_signal<bool> mr_req_valid{"mr_req_valid"}, mr_req_ready{"mr_req_ready"},
      mr_rsp_valid{"mr_rsp_valid"}, mr_rsp_ready{"mr_rsp_ready"}, mr_rsp_last{"mr_rsp_last"};
  sc_core::sc_signal<std::uint64_t> mr_req_addr{"mr_req_addr"};
  sc_core::sc_signal<std::uint32_t> mr_req_bytes{"mr_req_bytes"};
  sc_core::sc_signal<sc_dt::sc_bv<128>> mr_rsp_data{"mr_rsp_data"};
  sc_core::sc_signal<std::uint64_t> head{"head"}, used{"used"};
  sc_core::sc_signal<bool> full{"full"};
  sc_core::sc_signal<std::uint32_t> writer_state{"writer_state"}, reader_state{"reader_state"};
  sc_core::sc_signal<std::uint32_t> mutation{"mutation"};
  Block block{"block"};

  explicit PinBench(const sc_core::sc_module_name& name, std::uint32_t mutant = 0)
      : test::PinBenchClock(name) {
    if constexpr (std::is_same_v<Block, Vdelay_stream__mutants>) block.mutation_i(mutation);
    mutation.write(mutant);
    block.clk_i(clk);
    block.rst_ni(rst_n);
    block.cfg_base_i(cfg_base);
    block.cfg_capacity_i(cfg_capacity);
    block.cfg_entries_i(cfg_entries);
    block.cfg_index_bits_i(cfg_index_bits);
    block.in_valid_i(in_valid);
    block.in_ready_o(in_ready);
    block.in_kind_i(in_kind);
    block.in_triangle_i(in_triangle);
    block.in_state_i(in_state);
    block.done_valid_o(done_valid);
    block.done_ready_i(done_ready);
    block.done_bytes_o(done_bytes);
    block.mw_valid_o(mw_valid);
    block.mw_ready_i(mw_ready);
    block.mw_addr_o(mw_addr);
    block.mw_bytes_o(mw_bytes);
    block.mw_data_o(mw_data);
    block.mw_last_o(mw_last);
    block.rd_valid_i(rd_valid);
    block.rd_ready_o(rd_ready);
    block.rd_kind_i(rd_kind);
    block.rd_bytes_i(rd_bytes);
    block.rd_fault_drop_i(rd_fault_drop);
    block.rd_fault_dup_i(rd_fault_dup);
    block.rsp_valid_o(rsp_valid);
    block.rsp_ready_i(rsp_ready);
    block.rsp_triangle_o(rsp_triangle);
    block.rsp_state_o(rsp_state);
    block.rsp_error_o(rsp_error);
    block.mr_req_valid_o(mr_req_valid);
    block.mr_req_ready_i(mr_req_ready);
    block.mr_req_addr_o(mr_req_addr);
    block.mr_req_bytes_o(mr_req_bytes);
    block.mr_rsp_valid_i(mr_rsp_valid);
    block.mr_rsp_ready_o(mr_rsp_ready);
    block.mr_rsp_data_i(mr_rsp_data);
    block.mr_rsp_last_i(mr_rsp_last);
    block.head_o(head);
    block.used_o(used);
    block.full_o(full);
    block.writer_state_o(writer_state);
    block.reader_state_o(reader_state);
    cfg_capacity.write(256);
    cfg_entries.write(16);
    cfg_index_bits.write(4);
    done_ready.write(true);
    rsp_ready.write(true);
    mw_ready.write(true);
    mr_req_ready.write(true);
  }
};

using DesignBench = PinBench<Vdelay_stream>;
using MutantBench = PinBench<Vdelay_stream__mutants>;

// Runs `script` on the designed block's pins until its assertion named `label` stops the run.
void expectAssertion(const std::function<void(DesignBench&, int)>& script, const std::string& label,
                     const std::string& message) {
  DesignBench bench("bench");
  test::expectAssertion(bench, script, label, message);
}

TEST(DelayStreamRtl, AnEntryOfUnknownKindFailsTheBlocksAssertion) {
  expectAssertion(
      [](DesignBench& b, int cycle) {
        b.in_valid.write(cycle == 0);
        b.in_kind.write(3);
      },
      "in_kind_known", "an entry of unknown kind 3");
}

TEST(DelayStreamRtl, AnEntryWithdrawnBeforeItsReadyFailsTheBlocksAssertion) {
  // The first triangle is taken; the second waits while the writer looks the first up, and
  // is withdrawn.
  expectAssertion([](DesignBench& b, int cycle) { b.in_valid.write(cycle < 2); }, "in_valid_held",
                  "an entry withdrawn before it was taken");
}

TEST(DelayStreamRtl, AReadOfUnknownKindFailsTheBlocksAssertion) {
  expectAssertion(
      [](DesignBench& b, int cycle) {
        b.rd_valid.write(cycle == 0);
        b.rd_kind.write(3);
      },
      "rd_kind_known", "a read of unknown kind 3");
}

TEST(DelayStreamRtl, AReadOfNoBytesFailsTheBlocksAssertion) {
  expectAssertion(
      [](DesignBench& b, int cycle) {
        b.rd_valid.write(cycle == 0);
        b.rd_bytes.write(0);
      },
      "rd_entry_sized", "a read of an entry of no bytes");
}

TEST(DelayStreamRtl, ReadDataWithNoReadFailsTheBlocksAssertion) {
  expectAssertion([](DesignBench& b, int cycle) { b.mr_rsp_valid.write(cycle == 0); },
                  "no_data_unasked", "read data came with no read in flight");
}

// A read of bytes the writer has not written waits: nothing is read, no assertion fails.
TEST(DelayStreamRtl, AReadWaitsUntilItsBytesAreWritten) {
  DesignBench bench("bench");
  bool taken = false;
  bench.script = [&bench, &taken](int cycle) {
    bench.rd_valid.write(true);
    bench.rd_bytes.write(16);
    // From the second cycle on, the ready the request sees.
    taken |= cycle > 0 && bench.rd_ready.read();
  };
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_NS));
  EXPECT_FALSE(taken);
  EXPECT_FALSE(bench.mr_req_valid.read());
  EXPECT_EQ(bench.used.read(), 0u);
}

TEST(DelayStreamRtl, ARingShrunkBelowItsContentsFailsTheBlocksAssertion) {
  // A render state takes 4 bytes; the ring is then made 2 bytes long.
  expectAssertion(
      [](DesignBench& b, int cycle) {
        b.in_valid.write(cycle == 0);
        b.in_kind.write(1);
        if (cycle == 6) b.cfg_capacity.write(2);
      },
      "used_within_capacity", "the ring holds 4 bytes, more than its 2");
}

TEST(DelayStreamRtl, AHistoryThatIsNotAPowerOfTwoFailsTheBlocksAssertion) {
  expectAssertion([](DesignBench& b, int /*cycle*/) { b.cfg_entries.write(3); }, "entries_in_range",
                  "3 entries, not a power of two in 2..256");
}

// The mutant whose channels move on without their ready (kDelayStreamIgnoresReady): the
// pipeline's transactor takes every answer at once, so only pins held back show it.
void expectIgnoredReady(const std::function<void(MutantBench&, int)>& script,
                        const std::string& label, const std::string& message) {
  MutantBench bench("bench", modules::kDelayStreamIgnoresReady);
  test::expectAssertion(bench, script, label, message);
}

// A render state's word goes into the ring at cycle 0; at cycle 10 it is read back, the
// memory answering the read with the beat it was written (held with its valid), as soon as
// the reader takes data.
void writeThenReadAState(MutantBench& b, int cycle) {
  if (b.mw_valid.read()) b.mr_rsp_data.write(b.mw_data.read());
  b.in_valid.write(cycle == 0);
  b.in_kind.write(1);
  b.in_state.write(5);
  b.rd_valid.write(cycle == 10);
  b.rd_kind.write(1);
  b.rd_bytes.write(4);
  b.mr_rsp_valid.write(b.mr_rsp_ready.read());
  b.mr_rsp_last.write(true);
}

TEST(DelayStreamRtl, AWriteBeatMovedOnBeforeItsReadyFailsTheBlocksAssertion) {
  expectIgnoredReady(
      [](MutantBench& b, int cycle) {
        b.mw_ready.write(false);
        writeThenReadAState(b, cycle);
      },
      "mw_held", "a memory write beat changed before it was taken");
}

TEST(DelayStreamRtl, AReadRequestMovedOnBeforeItsReadyFailsTheBlocksAssertion) {
  expectIgnoredReady(
      [](MutantBench& b, int cycle) {
        b.mr_req_ready.write(cycle < 10);
        writeThenReadAState(b, cycle);
      },
      "mr_req_held", "a memory read request changed before it was taken");
}

TEST(DelayStreamRtl, AnEntryMovedOnBeforeItsReadyFailsTheBlocksAssertion) {
  expectIgnoredReady(
      [](MutantBench& b, int cycle) {
        b.rsp_ready.write(false);
        writeThenReadAState(b, cycle);
      },
      "rsp_held", "an entry changed before Stage 2 took it");
}

// The same scripts on the block as designed fail no assertion: the mutation is what fails.
TEST(DelayStreamRtl, TheDesignWaitsForEveryReady) {
  MutantBench bench("bench", 0);
  bench.script = [&bench](int cycle) {
    bench.mw_ready.write(cycle > 4);
    bench.mr_req_ready.write(cycle > 14);
    bench.rsp_ready.write(cycle > 30);
    writeThenReadAState(bench, cycle);
  };
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_NS));
  EXPECT_EQ(bench.used.read(), 0u);
  EXPECT_EQ(bench.rsp_state.read(), 5u);
}

// Reached in the pipeline too, where the check of the reader's answers names it first.
TEST(DelayStreamRtl, AReadFreeingMoreThanTheRingHoldsFailsTheBlocksAssertion) {
  MutantBench bench("bench", modules::kDelayStreamFreesABeatTooMany.number);
  test::expectAssertion<MutantBench>(bench, writeThenReadAState, "free_within_used",
                                     "20 bytes read back, the ring holds 4");
}

}  // namespace
}  // namespace hsvsim::rtl
