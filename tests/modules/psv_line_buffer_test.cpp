// The PSV line register of Stage 1 and Stage 2 against a byte array standing for the cache.

#include "modules/psv_line_buffer.h"

#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace hsvsim::test {
namespace {

struct Transfer {
  bool write;
  std::uint64_t address;
  std::uint32_t length;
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

  std::vector<std::uint8_t> memory_;
  std::vector<Transfer> log_;
  hw::PsvLineBuffer line_;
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
  *line_.entry(2) = 0xab;
  line_.markChanged();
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

}  // namespace
}  // namespace hsvsim::test
