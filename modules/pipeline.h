#pragma once
// One shadow-volume pipeline for one algorithm (docs/hardware.md): Z unit, setup, Stage 1 (H and
// H+DB only; BF and DB bypass it), the delay stream and the PSV-buffer pool, Stage 2 and
// the lighting pass, over its own memory system. Frames go in as tokens on `input`
// (FrameBegin, one Volume per shadow volume, FrameEnd) and come back on `done`.

#include <memory>

#include <systemc>

#include "config/pipeline_config.h"
#include "golden/algorithm.h"
#include "modules/debug_hooks.h"
#include "modules/delay_stream.h"
#include "modules/frame_layout.h"
#include "modules/lighting_unit.h"
#include "modules/memory_system.h"
#include "modules/pipeline_tokens.h"
#include "modules/psv_buffer_pool.h"
#include "modules/setup_unit.h"
#include "modules/socket_binder.h"
#include "modules/stage1.h"
#include "modules/stage2.h"
#include "modules/tile_decider.h"
#include "modules/z_unit.h"

namespace hsvsim::modules {

class Pipeline : public sc_core::sc_module {
 public:
  sc_core::sc_fifo<Token> input;
  sc_core::sc_fifo<std::shared_ptr<FrameWork>> done;

  // Every frame of the run has width x height pixels. `hooks`: the fault armed for the run
  // and the trace it records into (modules/debug_hooks.h). Throws config::ConfigError when
  // the frame's buffers do not fit the DRAM.
  Pipeline(const sc_core::sc_module_name& name, golden::Algorithm algorithm,
           const config::PipelineConfig& config, std::uint32_t width, std::uint32_t height,
           const DebugHooks& hooks = {});

  golden::Algorithm algorithm() const { return algorithm_; }
  const config::PipelineConfig& config() const { return config_; }
  const FrameLayout& layout() const { return layout_; }
  MemorySystem& memory() { return memory_; }
  const DelayStreamController* delayStream() const { return stream_.get(); }
  const PsvBufferPool* psvPool() const { return pool_.get(); }  // null for BF and DB
  // The units in pipeline order (Stage 1 only for H and H+DB).
  std::vector<const Unit*> units() const;
  const Stage1* stage1() const { return stage1_.get(); }  // null for BF and DB
  const Stage2& stage2() const { return stage2_; }
  const TileDecider* tileDecider() const { return decider_.get(); }  // null: Stage 2's own

 private:
  // The units and the DRAM record into `trace`; with a traced tile, the addresses of its
  // depth, stencil and PSV entries go into the trace's ranges.
  void traceInto(mem::TransactionTrace& trace);

  golden::Algorithm algorithm_;
  config::PipelineConfig config_;
  FrameLayout layout_;
  MemorySystem memory_;
  SocketBinder control_binder_;          // the units' control ports to the pool and the controller
  std::unique_ptr<PsvBufferPool> pool_;  // H and H+DB: the TLM unit or the RTL
  std::unique_ptr<DelayStreamController> stream_;
  std::unique_ptr<TileDecider> decider_;  // H and H+DB with rtl.stage2_decide
  sc_core::sc_fifo<Token> z_to_setup_, setup_out_, stage1_to_stage2_, stage2_to_lighting_;
  ZUnit z_;
  SetupUnit setup_;
  std::unique_ptr<Stage1> stage1_;
  Stage2 stage2_;
  LightingUnit lighting_;
};

}  // namespace hsvsim::modules
