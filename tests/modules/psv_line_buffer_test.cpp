// The PSV line register of Stage 1 and Stage 2 against a byte array standing for the cache.

#include "modules/psv_line_buffer.h"

#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace hsvsim::test {
namespace {

struct Transfer {
  bool write;
  std::uint64_t address;
  std::uint32_t length;
  bool ahead = false;  // a load issued ahead of its use
};

class PsvLineBufferTest : public ::testing::Test {
 protected:
  static constexpr std::uint32_t kLine = 64;

  PsvLineBufferTest()
      : memory_(4 * kLine),
        line_(kLine,
              [this](bool write, std::uint64_t address, std::uint8_t* data, std::uint32_t length) {
                log_.push_back({write, address, length});
                if (write) {
                  std::memcpy(&memory_[address], data, length);
                } else {
                  std::memcpy(data, &memory_[address], length);
                }
              }) {
    for (std::size_t i = 0; i < memory_.size(); ++i) memory_[i] = static_cast<std::uint8_t>(i);
  }

  // Loads ahead copy the data when issued, as the loosely-timed port does; finishing one
  // is logged as a read of length 0.
  void readAhead(std::uint32_t window) {
    line_.setReadAhead(
        window,
        [this](std::uint64_t address, std::uint8_t* data, std::uint32_t length) {
          log_.push_back({false, address, length, true});
          std::memcpy(data, &memory_[address], length);
          return address;
        },
        [this](std::uint64_t token) {
          log_.push_back({false, token, 0, true});
        });
  }
  // The unit changes an entry in the register.
  void change(std::uint64_t address, std::uint8_t value) {
    *line_.entry(address) = value;
    line_.markChanged();
  }
  std::vector<std::uint64_t> loadsAhead() const {
    std::vector<std::uint64_t> a;
    for (const Transfer& t : log_) {
      if (t.ahead && t.length > 0) a.push_back(t.address);
    }
    return a;
  }

  std::vector<std::uint8_t> memory_;
  std::vector<Transfer> log_;
  modules::PsvLineBuffer line_;
};

TEST_F(PsvLineBufferTest, LoadsTheWholeLineOnceAndServesItsEntriesFromTheRegister) {
  EXPECT_EQ(*line_.entry(kLine + 6), kLine + 6);
  EXPECT_EQ(*line_.entry(kLine + 62), kLine + 62);
  EXPECT_EQ(*line_.entry(kLine), kLine);
  ASSERT_EQ(log_.size(), 1u);
  EXPECT_FALSE(log_[0].write);
  EXPECT_EQ(log_[0].address, kLine);
  EXPECT_EQ(log_[0].length, kLine);
}

TEST_F(PsvLineBufferTest, WritesAChangedLineBackWhenLeavingIt) {
  change(2, 0xab);
  EXPECT_EQ(memory_[2], 2) << "the change stays in the register until the line is left";
  EXPECT_EQ(*line_.entry(3 * kLine + 1), 3 * kLine + 1);
  ASSERT_EQ(log_.size(), 3u);
  EXPECT_FALSE(log_[0].write);
  EXPECT_TRUE(log_[1].write);
  EXPECT_EQ(log_[1].address, 0u);
  EXPECT_EQ(log_[1].length, kLine);
  EXPECT_FALSE(log_[2].write);
  EXPECT_EQ(log_[2].address, 3 * kLine);
  EXPECT_EQ(memory_[2], 0xab);
}

TEST_F(PsvLineBufferTest, AnUnchangedLineIsNotWrittenBack) {
  line_.entry(5);
  line_.entry(kLine + 5);
  line_.flush();
  ASSERT_EQ(log_.size(), 2u);
  EXPECT_FALSE(log_[0].write);
  EXPECT_FALSE(log_[1].write);
}

TEST_F(PsvLineBufferTest, FlushWritesBackAndForgetsTheLine) {
  *line_.entry(kLine + 9) = 7;
  line_.markChanged();
  line_.flush();
  EXPECT_EQ(memory_[kLine + 9], 7);
  // Another writer changes the line in memory: the next access must see it.
  memory_[kLine + 9] = 8;
  EXPECT_EQ(*line_.entry(kLine + 9), 8);
  ASSERT_EQ(log_.size(), 3u);
  EXPECT_TRUE(log_[1].write);
  EXPECT_FALSE(log_[2].write);
  line_.flush();
  EXPECT_EQ(log_.size(), 3u) << "a second flush has nothing to write";
}

TEST_F(PsvLineBufferTest, PlannedLinesLoadUpToTheWindowAheadOfTheirUse) {
  readAhead(2);
  line_.startRun();
  line_.plan(0);
  line_.plan(5);  // the same line: planned once
  line_.plan(kLine);
  line_.plan(2 * kLine);
  EXPECT_EQ(loadsAhead(), (std::vector<std::uint64_t>{0, kLine})) << "two ahead, the third waits";
  EXPECT_EQ(*line_.entry(5), 5);
  EXPECT_EQ(loadsAhead(), (std::vector<std::uint64_t>{0, kLine, 2 * kLine}))
      << "taking the first line frees a register for the third";
  EXPECT_EQ(*line_.entry(kLine + 1), kLine + 1);
  EXPECT_EQ(*line_.entry(2 * kLine + 2), 2 * kLine + 2);
  line_.flush();
  for (const Transfer& t : log_) EXPECT_TRUE(t.ahead) << "no load at the time of use";
}

TEST_F(PsvLineBufferTest, ARunThatStartsWithTheLineInUseKeepsItsChanges) {
  // A set-up triangle of two pieces: the second starts in the line the first ended in,
  // whose change is still in the register.
  readAhead(4);
  line_.startRun();
  line_.plan(kLine);
  change(kLine + 3, 0xa1);
  line_.startRun();
  line_.plan(kLine + 8);
  line_.plan(2 * kLine);
  EXPECT_EQ(*line_.entry(kLine + 3), 0xa1) << "served by the register, not reloaded";
  EXPECT_EQ(*line_.entry(2 * kLine), 2 * kLine);
  line_.flush();
  EXPECT_EQ(memory_[kLine + 3], 0xa1);
}

TEST_F(PsvLineBufferTest, ARunThatStartsElsewhereWritesTheLineInUseBackBeforeItsLoads) {
  // The second piece goes back to the first piece's last line after another: its load
  // must see the first piece's change.
  readAhead(4);
  line_.startRun();
  line_.plan(kLine);
  change(kLine + 3, 0xa2);
  line_.startRun();
  line_.plan(0);
  line_.plan(kLine);
  EXPECT_EQ(*line_.entry(1), 1);
  EXPECT_EQ(*line_.entry(kLine + 3), 0xa2);
  line_.flush();
}

TEST_F(PsvLineBufferTest, WithoutAWindowPlansAreIgnoredAndLinesLoadWhenReached) {
  readAhead(0);
  line_.startRun();
  line_.plan(kLine);
  EXPECT_TRUE(log_.empty());
  EXPECT_EQ(*line_.entry(kLine), kLine);
  ASSERT_EQ(log_.size(), 1u);
  EXPECT_FALSE(log_[0].ahead);
}

TEST_F(PsvLineBufferTest, UsingLinesOutOfTheirPlannedOrderIsAnError) {
  readAhead(2);
  line_.startRun();
  line_.plan(0);
  line_.plan(kLine);
  EXPECT_THROW(line_.entry(kLine), std::logic_error);
}

TEST_F(PsvLineBufferTest, FlushingWithPlannedLinesUnusedIsAnError) {
  readAhead(2);
  line_.startRun();
  line_.plan(kLine);
  EXPECT_THROW(line_.flush(), std::logic_error);
  EXPECT_THROW(line_.startRun(), std::logic_error);
}

TEST_F(PsvLineBufferTest, PlanningTheLineInUseAgainWithinARunIsAnError) {
  readAhead(2);
  line_.startRun();
  line_.plan(0);
  line_.entry(0);
  line_.startRun();
  line_.plan(0);  // the run starts with the line in use
  line_.plan(kLine);
  EXPECT_THROW(line_.plan(0), std::logic_error);
}

TEST_F(PsvLineBufferTest, PlanningOutsideARunIsAnError) {
  readAhead(2);
  EXPECT_THROW(line_.plan(0), std::logic_error);
}

TEST_F(PsvLineBufferTest, ARunAfterOneOfOnlyTheLineInUseWritesThatLineBackBeforeItsLoads) {
  // Found on sponza (H, 8x8 tiles): the second piece of a triangle used only the line the
  // first ended in, and the third went to another line and back to that one.
  readAhead(4);
  line_.startRun();
  line_.plan(kLine);
  change(kLine + 3, 0xa3);
  line_.startRun();
  line_.plan(kLine + 4);
  change(kLine + 4, 0xa4);
  line_.startRun();
  line_.plan(0);
  line_.plan(kLine);
  EXPECT_EQ(*line_.entry(0), 0);
  EXPECT_EQ(*line_.entry(kLine + 3), 0xa3);
  EXPECT_EQ(*line_.entry(kLine + 4), 0xa4);
  line_.flush();
}

TEST_F(PsvLineBufferTest, AWritePastTheRegisterFlushesItAndHoldsTheLinesItCovers) {
  using Range = std::pair<std::uint64_t, std::uint64_t>;
  std::vector<Range> held, released;
  line_.setInterlock([&](std::uint64_t f, std::uint64_t l) { held.emplace_back(f, l); },
                     [&](std::uint64_t f, std::uint64_t l) { released.emplace_back(f, l); });
  change(kLine + 1, 0xb3);
  std::vector<std::uint8_t> zeros(kLine + 16, 0);
  line_.writePast(kLine + 32, zeros.data(), static_cast<std::uint32_t>(zeros.size()));
  EXPECT_EQ(memory_[kLine + 1], 0xb3) << "the register went back first";
  EXPECT_EQ(memory_[kLine + 32], 0);
  EXPECT_EQ(memory_[2 * kLine + 47], 0);
  EXPECT_EQ(memory_[2 * kLine + 48], 2 * kLine + 48);
  // The register's line while in use, then the block's two lines as one range.
  EXPECT_EQ(held, (std::vector<Range>{{kLine, kLine}, {kLine, 2 * kLine}}));
  EXPECT_EQ(released, (std::vector<Range>{{kLine, kLine}, {kLine, 2 * kLine}}));
}

}  // namespace
}  // namespace hsvsim::test
