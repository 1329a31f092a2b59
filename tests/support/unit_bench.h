#pragma once
// A small testbench for one hardware unit: the frame's memory system, a source thread that
// writes a script of tokens into the unit's input FIFO, and a sink thread that collects
// what the unit sends on. Debug reads of memory go through their own port.

#include <functional>
#include <memory>
#include <vector>

#include <systemc>

#include "config/pipeline_config.h"
#include "golden/frame_context.h"
#include "modules/frame_layout.h"
#include "modules/memory_port.h"
#include "modules/memory_system.h"
#include "modules/pipeline_tokens.h"

namespace hsvsim::test {

class UnitBench : public sc_core::sc_module {
 public:
  sc_core::sc_fifo<modules::Token> to_unit, from_unit;
  config::PipelineConfig config;
  modules::FrameLayout layout;
  modules::MemorySystem memory;
  modules::MemoryPort debug;
  std::vector<modules::Token> script, received;

  // Appends every volume of the frame, set up as ctx did, as BSV, one token per input
  // triangle and ESV; returns the volumes in order.
  std::vector<std::shared_ptr<modules::VolumeWork>> scriptVolumes(
      const std::shared_ptr<modules::FrameWork>& work, const golden::FrameContext& ctx) {
    std::vector<std::shared_ptr<modules::VolumeWork>> volumes;
    for (std::size_t v = 0; v < ctx.frame.volumes.size(); ++v) {
      auto vw = std::make_shared<modules::VolumeWork>();
      vw->source = &ctx.frame.volumes[v];
      vw->prepared = ctx.volumes[v];
      volumes.push_back(vw);
      script.push_back(modules::Token{modules::TokenKind::VolumeBegin, work, vw, 0});
      for (std::uint32_t i = 0; i < ctx.frame.volumes[v].triangles.size(); ++i) {
        script.push_back(modules::Token{modules::TokenKind::Triangle, work, vw, i});
      }
      script.push_back(modules::Token{modules::TokenKind::VolumeEnd, work, vw, 0});
    }
    return volumes;
  }
  // Runs in the source thread before the script: memory can be written once elaborated.
  std::function<void()> prepare;

  UnitBench(const sc_core::sc_module_name& name, const config::PipelineConfig& c,
            std::uint32_t width, std::uint32_t height)
      : sc_core::sc_module(name),
        to_unit("to_unit", 64),
        from_unit("from_unit", 64),
        config(c),
        layout(golden::TileGrid(width, height, c.frame.tile_size), c.memory.psv_buffers,
               c.memory.delay_stream_bytes, c.stage1.shared_sample),
        memory("memory", config.memory, layout, config.pipeline.timing),
        debug("debug", 1, config.pipeline.timing) {
    debug.socket.bind(memory.interconnect().target_socket);
    SC_HAS_PROCESS(UnitBench);
    SC_THREAD(source);
    SC_THREAD(sink);
  }

 private:
  void source() {
    if (prepare) prepare();
    for (const modules::Token& t : script) to_unit.write(t);
  }
  void sink() {
    for (;;) received.push_back(from_unit.read());
  }
};

}  // namespace hsvsim::test
