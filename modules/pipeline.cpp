#include "modules/pipeline.h"

#include "config/config_error.h"
#include "modules/psv_pool.h"
#include "modules/rtl_mutations.h"
#include "rtl/delay_stream_transactor.h"
#include "rtl/psv_pool_transactor.h"
#include "rtl/stage2_decide_transactor.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {
namespace {

std::unique_ptr<PsvBufferPool> makePool(const config::PipelineConfig& config,
                                        const DebugHooks& hooks) {
  if (config.rtl.psvPool() || mutates(hooks.fault, "psv_pool")) {
    return std::make_unique<rtl::PsvPoolTransactor>("psv_pool", config, hooks.fault,
                                                    hooks.rtl_coverage);
  }
  return std::make_unique<PsvPool>("psv_pool", config.memory.psv_buffers, config.pipeline.timing,
                                   hooks.fault);
}

std::unique_ptr<DelayStreamController> makeStream(const config::PipelineConfig& config,
                                                  const FrameLayout& layout,
                                                  const DebugHooks& hooks) {
  if (config.rtl.delayStream() || mutates(hooks.fault, "delay_stream")) {
    return std::make_unique<rtl::DelayStreamTransactor>("delay_stream", config, layout, hooks.fault,
                                                        hooks.rtl_coverage);
  }
  return std::make_unique<DelayStream>("delay_stream", layout, config.delay_stream.outstanding,
                                       config.pipeline.timing, hooks.fault,
                                       config.delay_stream.history_entries);
}

std::unique_ptr<TileDecider> makeDecider(const config::PipelineConfig& config,
                                         golden::Algorithm algorithm, const DebugHooks& hooks) {
  if (!golden::isHierarchical(algorithm)) return nullptr;
  if (!config.rtl.stage2Decide() && !mutates(hooks.fault, "stage2_decide")) return nullptr;
  return std::make_unique<rtl::Stage2DecideTransactor>("stage2_decide", config, hooks.fault,
                                                       hooks.rtl_coverage);
}

golden::TileGrid checkedGrid(const config::PipelineConfig& config, std::uint32_t width,
                             std::uint32_t height) {
  if (width == 0 || height == 0 || width > golden::kMaxFrameDimension ||
      height > golden::kMaxFrameDimension) {
    throw config::ConfigError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                              " is outside 1..16384");
  }
  return golden::TileGrid(width, height, config.frame.tile_size);
}

const FrameLayout& checkedLayout(const FrameLayout& layout, const config::PipelineConfig& config) {
  if (layout.map().end() > config.memory.dram.capacity_bytes) {
    throw config::ConfigError("dram.capacity_bytes: the frame's buffers need " +
                              std::to_string(layout.map().end()) + " bytes");
  }
  return layout;
}

}  // namespace

Pipeline::Pipeline(const sc_core::sc_module_name& name, golden::Algorithm algorithm,
                   const config::PipelineConfig& config, std::uint32_t width, std::uint32_t height,
                   const DebugHooks& hooks)
    : sc_core::sc_module(name),
      input("input", static_cast<int>(config.pipeline.fifo_depth)),
      done("done", 1),
      algorithm_(algorithm),
      config_(config),
      layout_(checkedGrid(config, width, height), config.memory.psv_buffers,
              config.memory.delay_stream_bytes, config.stage1.shared_sample,
              config.stage1.clear_block_pixels),
      memory_("memory", config_.memory, checkedLayout(layout_, config_), config_.pipeline.timing,
              config_.pipeline.protocol_checks, hooks.fault),
      control_binder_(config_.pipeline.protocol_checks),
      pool_(golden::isHierarchical(algorithm) ? makePool(config_, hooks) : nullptr),
      stream_(golden::isHierarchical(algorithm) ? makeStream(config_, layout_, hooks) : nullptr),
      decider_(makeDecider(config_, algorithm, hooks)),
      z_to_setup_("z_to_setup", static_cast<int>(config.pipeline.fifo_depth)),
      setup_out_("setup_out", static_cast<int>(config.pipeline.fifo_depth)),
      stage1_to_stage2_("stage1_to_stage2", static_cast<int>(config.pipeline.fifo_depth)),
      stage2_to_lighting_("stage2_to_lighting", static_cast<int>(config.pipeline.fifo_depth)),
      z_("z_unit", config_, layout_),
      setup_("setup", config_),
      stage1_(golden::isHierarchical(algorithm)
                  ? std::make_unique<Stage1>("stage1", config_, layout_,
                                             golden::usesDepthBounds(algorithm), *pool_,
                                             hooks.fault)
                  : nullptr),
      stage2_("stage2", config_, layout_, algorithm, pool_.get(), hooks.fault, decider_.get()),
      lighting_("lighting", config_, layout_, algorithm,
                [this](sc_core::sc_time& delay) { memory_.flushCaches(delay); }) {
  z_.input(input);
  z_.output(z_to_setup_);
  setup_.input(z_to_setup_);
  setup_.output(setup_out_);
  if (stage1_) {
    stage1_->input(setup_out_);
    stage1_->markers(stage1_to_stage2_);
    stage2_.input(stage1_to_stage2_);
  } else {
    stage2_.input(setup_out_);
  }
  stage2_.output(stage2_to_lighting_);
  lighting_.input(stage2_to_lighting_);
  lighting_.done(done);

  memory_.attach(z_.memory_port.socket);
  memory_.attach(setup_.memory_port.socket);
  if (stage1_) memory_.attach(stage1_->memory_port.socket);
  memory_.attach(stage2_.memory_port.socket);
  memory_.attach(lighting_.memory_port.socket);
  if (stream_) {
    memory_.attach(stream_->write_port.socket);
    memory_.attach(stream_->read_port.socket);
    control_binder_.bind(stage1_->stream_port.socket, stream_->writer.socket);
    control_binder_.bind(stage1_->pool_port.socket, pool_->lock.socket);
    control_binder_.bind(stage2_.stream_port->socket, stream_->reader.socket);
    control_binder_.bind(stage2_.pool_port->socket, pool_->release.socket);
  }
  if (hooks.trace) traceInto(*hooks.trace);
}

void Pipeline::traceInto(mem::TransactionTrace& trace) {
  z_.traceInto(&trace);
  setup_.traceInto(&trace);
  if (stage1_) stage1_->traceInto(&trace);
  stage2_.traceInto(&trace);
  lighting_.traceInto(&trace);
  if (stream_) {
    stream_->write_port.traceInto(&trace);
    stream_->read_port.traceInto(&trace);
  }
  memory_.dram().traceInto(&trace);
  const auto tile = trace.tile();
  if (!tile || *tile >= layout_.grid().tileCount()) return;
  const std::uint64_t pixels = layout_.tilePixels();
  trace.addRange({layout_.depthTile(*tile), layout_.depthTile(*tile) + 4 * pixels});
  trace.addRange({layout_.stencilTile(*tile), layout_.stencilTile(*tile) + pixels});
  if (!golden::isHierarchical(algorithm_)) return;
  for (std::uint32_t b = 0; b < config_.memory.psv_buffers; ++b) {
    trace.addRange({layout_.psvEntry(b, *tile), layout_.psvEntry(b, *tile) + kPsvEntryBytes});
  }
}

std::vector<const Unit*> Pipeline::units() const {
  std::vector<const Unit*> u{&z_, &setup_};
  if (stage1_) u.push_back(stage1_.get());
  u.push_back(&stage2_);
  u.push_back(&lighting_);
  return u;
}

}  // namespace hsvsim::modules
