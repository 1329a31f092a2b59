#pragma once
// A scripted Stage 1 and Stage 2 on a delay-stream controller's writer and reader targets,
// over the memory system, and the scripts both twins' tests drive
// (tests/modules/delay_stream_test.cpp, tests/rtl/delay_stream_transactor_test.cpp):
// triangles come back in order, bit for bit, across the end of the ring, and the ring holds
// them compressed (a vertex seen before costs no bytes); a render state goes into the ring
// only when it changes; a volume's entries wait for its classification unless the ring is
// full, when they go to the reader early; the end of a classified volume is answered as
// such; the statistics say what happened.

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <systemc>

#include "config/pipeline_config.h"
#include "modules/control_port.h"
#include "modules/delay_stream.h"
#include "modules/delay_stream_controller.h"
#include "modules/frame_layout.h"
#include "modules/memory_system.h"

namespace hsvsim::test {

// Triangle i: three vertices not seen before (50 encoded bytes: 2 of header, 3 x 16).
inline golden::ClipTriangle triangle(std::uint8_t i) {
  golden::ClipTriangle t;
  for (int k = 0; k < 3; ++k) t.v[k] = glm::vec4(i, k, 0.5F, 1.0F + static_cast<float>(i));
  return t;
}

inline std::vector<std::uint8_t> bytesOf(const golden::ClipTriangle& t) {
  std::vector<std::uint8_t> b(sizeof t.v);
  std::memcpy(b.data(), t.v.data(), sizeof t.v);
  return b;
}

// Makes the controller under test.
using StreamFactory = std::function<std::unique_ptr<modules::DelayStreamController>(
    const config::PipelineConfig&, const modules::FrameLayout&)>;

// The TLM unit, with the run's armed fault and the configuration's history.
inline std::unique_ptr<modules::DelayStreamController> tlmStream(const config::PipelineConfig& c,
                                                                 const modules::FrameLayout& layout,
                                                                 mem::ArmedFault fault = nullptr) {
  return std::make_unique<modules::DelayStream>("delay_stream", layout, c.delay_stream.outstanding,
                                                c.pipeline.timing, fault,
                                                c.delay_stream.history_entries);
}

class RingBench : public sc_core::sc_module {
 public:
  config::PipelineConfig config;
  modules::FrameLayout layout;
  modules::MemorySystem memory;
  std::unique_ptr<modules::DelayStreamController> owned;
  modules::DelayStreamController& stream;
  modules::ControlPort writer_port, reader_port;
  modules::VolumeWork volume;
  std::function<void(RingBench&)> write_script, read_script;
  bool writer_done = false, reader_done = false;

  RingBench(const sc_core::sc_module_name& name, const config::PipelineConfig& c,
            const StreamFactory& make)
      : sc_core::sc_module(name),
        config(c),
        layout(golden::TileGrid(64, 64, 8), 1, c.memory.delay_stream_bytes),
        memory("memory", config.memory, layout, config.pipeline.timing),
        owned(make(config, layout)),
        stream(*owned),
        writer_port("writer_port", config.pipeline.timing),
        reader_port("reader_port", config.pipeline.timing) {
    stream.write_port.socket.bind(memory.interconnect().target_socket);
    stream.read_port.socket.bind(memory.interconnect().target_socket);
    writer_port.socket.bind(stream.writer.socket);
    reader_port.socket.bind(stream.reader.socket);
    SC_HAS_PROCESS(RingBench);
    SC_THREAD(writer);
    SC_THREAD(reader);
  }

  // Stage 1's side: a register write for the volume; returns the bytes that went into the
  // ring.
  std::uint32_t writeRegister(std::uint64_t address, std::vector<std::uint8_t> bytes,
                              std::uint32_t triangle = 0) {
    modules::DelayStreamExtension x;
    x.volume = &volume;
    x.entry.triangle = triangle;
    modules::ControlPort::Request r{true, address, bytes.data(),
                                    static_cast<std::uint32_t>(bytes.size())};
    r.attach(x);
    wait(writer_port.transport(r));
    return x.length;
  }
  std::uint32_t writeTriangle(std::uint8_t i) {
    return writeRegister(modules::DelayStreamRegisters::kEntry, bytesOf(triangle(i)), i);
  }
  std::uint32_t writeRenderState(golden::StencilMethod method) {
    return writeRegister(modules::DelayStreamRegisters::kRenderState,
                         {static_cast<std::uint8_t>(method), 0, 0, 0});
  }
  void writeClassified() {
    writeRegister(modules::DelayStreamRegisters::kClassified, {0, 0, 0, 0});
  }
  // Stage 2's side: the volume's next entry, its bytes in `bytes`.
  modules::DelayStreamExtension readEntry(std::vector<std::uint8_t>& bytes) {
    modules::DelayStreamExtension x;
    x.volume = &volume;
    bytes.assign(modules::DelayStreamRegisters::kTriangleBytes, 0);
    modules::ControlPort::Request r{false, modules::DelayStreamRegisters::kEntry, bytes.data(),
                                    static_cast<std::uint32_t>(bytes.size())};
    r.attach(x);
    wait(reader_port.transport(r));
    bytes.resize(x.length);
    return x;
  }
  double statistic(const std::string& name) const {
    for (const mem::Statistic& s : stream.statistics()) {
      if (s.name == name) return s.value;
    }
    return -1;
  }

 private:
  void writer() {
    write_script(*this);
    writer_done = true;
  }
  void reader() {
    read_script(*this);
    reader_done = true;
  }
};

inline config::PipelineConfig configWithRing(const char* timing, std::uint64_t ring_bytes) {
  config::PipelineConfig c;
  c.pipeline.timing = *config::timingModeNamed(timing);
  c.memory.delay_stream_bytes = ring_bytes;
  return c;
}

inline void entriesComeBackInOrderAcrossTheRingEnd(const char* timing, const StreamFactory& make) {
  // 128 bytes: a render state (4 bytes) and triangles of 50 encoded bytes wrap around the
  // end of the ring again and again, and the third triangle finds the ring full while the
  // volume is not yet classified.
  RingBench bench("bench", configWithRing(timing, 128), make);
  std::vector<std::uint32_t> written;
  bench.write_script = [&](RingBench& b) {
    written.push_back(b.writeRenderState(golden::StencilMethod::ZPass));
    written.push_back(b.writeRenderState(golden::StencilMethod::ZPass));  // unchanged
    for (std::uint8_t i = 0; i < 20; ++i) written.push_back(b.writeTriangle(i));
    b.writeClassified();
  };
  std::vector<bool> classified;
  bench.read_script = [&](RingBench& b) {
    std::vector<std::uint8_t> bytes;
    const modules::DelayStreamExtension state = b.readEntry(bytes);
    EXPECT_EQ(state.entry.kind, modules::RingEntryKind::RenderState);
    EXPECT_EQ(state.entry.bytes, 4u);
    EXPECT_EQ(bytes.at(0), static_cast<std::uint8_t>(golden::StencilMethod::ZPass));
    for (std::uint8_t i = 0; i < 20; ++i) {
      const modules::DelayStreamExtension x = b.readEntry(bytes);
      ASSERT_FALSE(x.volume_end) << "entry " << int(i);
      EXPECT_EQ(x.entry.kind, modules::RingEntryKind::Triangle);
      EXPECT_EQ(x.entry.triangle, i);
      EXPECT_EQ(x.entry.bytes, 50u);
      EXPECT_EQ(bytes, bytesOf(triangle(i))) << "entry " << int(i);
      classified.push_back(x.classified);
    }
    const modules::DelayStreamExtension end = b.readEntry(bytes);
    EXPECT_TRUE(end.volume_end);
    EXPECT_TRUE(end.classified);
    EXPECT_EQ(end.length, 0u);
  };
  sc_core::sc_start();
  ASSERT_TRUE(bench.writer_done);
  ASSERT_TRUE(bench.reader_done);
  std::vector<std::uint32_t> expected{4, 0};
  expected.insert(expected.end(), 20, 50);
  EXPECT_EQ(written, expected);
  // Nothing went out before the ring was full, so the first triangles came back unclassified.
  EXPECT_FALSE(classified.front());
  EXPECT_EQ(bench.stream.occupancy(), 0u);
  EXPECT_EQ(bench.statistic("bytes_written"), 1004);
  EXPECT_EQ(bench.statistic("bytes_read"), 1004);
  EXPECT_GE(bench.statistic("full_waits"), 1);
  EXPECT_EQ(bench.statistic("volumes_started_early"), 1);
  EXPECT_EQ(bench.statistic("volumes_classified"), 1);
  EXPECT_EQ(bench.memory.dram().bytesWritten(mem::TrafficClass::DelayStream), 1004u);
  EXPECT_EQ(bench.memory.dram().bytesRead(mem::TrafficClass::DelayStream), 1004u);
}

inline void entriesWaitForTheClassification(const char* timing, const StreamFactory& make) {
  // The second triangle repeats the first one's vertices: 2 header bytes only.
  constexpr std::array<std::uint8_t, 3> kOrder{0, 0, 1};
  // A ring with room for all: the reader asks at once and is answered only once the writer
  // has reported the classification complete, 1 us after its last entry.
  const sc_core::sc_time classified_at(1, sc_core::SC_US);
  RingBench bench("bench", configWithRing(timing, 1024), make);
  std::vector<std::uint32_t> written;
  bench.write_script = [&](RingBench& b) {
    for (const std::uint8_t i : kOrder) written.push_back(b.writeTriangle(i));
    sc_core::wait(classified_at - sc_core::sc_time_stamp());
    b.writeClassified();
  };
  sc_core::sc_time first_answer;
  bench.read_script = [&](RingBench& b) {
    std::vector<std::uint8_t> bytes;
    for (const std::uint8_t i : kOrder) {
      const modules::DelayStreamExtension x = b.readEntry(bytes);
      if (first_answer == sc_core::SC_ZERO_TIME) first_answer = sc_core::sc_time_stamp();
      ASSERT_FALSE(x.volume_end);
      EXPECT_TRUE(x.classified);
      EXPECT_EQ(bytes, bytesOf(triangle(i)));
    }
    EXPECT_TRUE(b.readEntry(bytes).volume_end);
  };
  sc_core::sc_start();
  ASSERT_TRUE(bench.reader_done);
  EXPECT_GE(first_answer, classified_at);
  EXPECT_EQ(written, (std::vector<std::uint32_t>{50, 2, 50}));
  EXPECT_EQ(bench.statistic("full_waits"), 0);
  EXPECT_EQ(bench.statistic("volumes_started_early"), 0);
}

}  // namespace hsvsim::test
