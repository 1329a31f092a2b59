// The delay-stream controller alone: entries come back in order with the bytes written,
// across the end of the ring; space is freed as entries are read; the writer-waiting flag
// and the statistics say what happened.

#include <gtest/gtest.h>

#include "modules/delay_stream.h"
#include "modules/memory_system.h"
#include "modules/pipeline_config.h"

namespace hsvsim::hw {
namespace {

class RingTester : public sc_core::sc_module {
 public:
  PipelineConfig config;
  FrameLayout layout;
  MemorySystem memory;
  DelayStream stream;
  bool done = false;

  RingTester(const sc_core::sc_module_name& name, const PipelineConfig& c)
      : sc_core::sc_module(name),
        config(c),
        layout(golden::TileGrid(64, 64, 8), 1, c.memory.delay_stream_bytes),
        memory("memory", config.memory, layout, config.timingMode()),
        stream("delay_stream", layout, config.delay_stream_outstanding, config.timingMode()) {
    stream.write_port.socket.bind(memory.interconnect().target_socket);
    stream.read_port.socket.bind(memory.interconnect().target_socket);
    SC_HAS_PROCESS(RingTester);
    SC_THREAD(run);
  }

 private:
  static std::vector<std::uint8_t> pattern(std::uint32_t n, std::uint8_t seed) {
    std::vector<std::uint8_t> b(n);
    for (std::uint32_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(seed * 31 + i);
    return b;
  }

  void run() {
    // 100 bytes: entries of 30 bytes wrap around the end of the ring again and again.
    EXPECT_EQ(stream.capacity(), 100u);
    sc_core::sc_time t;
    std::uint8_t next_read = 0;
    for (std::uint8_t i = 0; i < 20; ++i) {
      const auto bytes = pattern(30, i);
      if (!stream.fits(bytes.size())) {
        // Three entries fill 90 bytes; the fourth must wait for a read.
        EXPECT_EQ(stream.occupancy(), 90u);
        RingEntry e;
        std::vector<std::uint8_t> back;
        t = stream.pop(e, back, t);
        EXPECT_EQ(e.triangle, next_read);
        EXPECT_EQ(back, pattern(30, next_read)) << "entry " << int(next_read);
        ++next_read;
      }
      ASSERT_TRUE(stream.fits(bytes.size()));
      RingEntry e;
      e.triangle = i;
      t = stream.push(std::move(e), bytes, t);
    }
    while (!stream.empty()) {
      RingEntry e;
      std::vector<std::uint8_t> back;
      t = stream.pop(e, back, t);
      EXPECT_EQ(back, pattern(30, next_read));
      ++next_read;
    }
    EXPECT_EQ(next_read, 20);
    EXPECT_EQ(stream.occupancy(), 0u);
    stream.setWriterWaiting(true);
    EXPECT_TRUE(stream.writerWaiting());
    stream.setWriterWaiting(false);
    done = true;
  }
};

TEST(DelayStream, EntriesComeBackInOrderAcrossTheRingEnd) {
  PipelineConfig config;
  config.memory.delay_stream_bytes = 100;
  RingTester tester("tester", config);
  sc_core::sc_start();
  ASSERT_TRUE(tester.done);
  double written = 0, read = 0, waits = 0;
  for (const mem::Statistic& s : tester.stream.statistics()) {
    if (s.name == "bytes_written") written = s.value;
    if (s.name == "bytes_read") read = s.value;
    if (s.name == "full_waits") waits = s.value;
  }
  EXPECT_EQ(written, 600);
  EXPECT_EQ(read, 600);
  EXPECT_EQ(waits, 1);
  EXPECT_EQ(tester.memory.dram().bytesWritten(mem::TrafficClass::DelayStream), 600u);
  EXPECT_EQ(tester.memory.dram().bytesRead(mem::TrafficClass::DelayStream), 600u);
}

}  // namespace
}  // namespace hsvsim::hw
