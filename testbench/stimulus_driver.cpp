#include "testbench/stimulus_driver.h"

namespace hsvsim::testbench {

StimulusDriver::StimulusDriver(const sc_core::sc_module_name& name, modules::Pipeline& pipeline,
                               const std::vector<golden::Frame>& frames, FrameSink sink)
    : sc_core::sc_module(name),
      pipeline_(pipeline),
      frames_(frames),
      sink_(std::move(sink)),
      finished_event_("finished") {
  SC_HAS_PROCESS(StimulusDriver);
  SC_THREAD(run);
}

void StimulusDriver::run() {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const golden::Frame& f = frames_[i];
    auto work = std::make_shared<modules::FrameWork>(f, pipeline_.config().frame.tile_size);
    pipeline_.input.write(modules::Token{modules::TokenKind::FrameBegin, work, nullptr, 0});
    for (const golden::ShadowVolume& v : f.volumes) {
      auto volume = std::make_shared<modules::VolumeWork>();
      volume->source = &v;
      pipeline_.input.write(modules::Token{modules::TokenKind::Volume, work, volume, 0});
    }
    pipeline_.input.write(modules::Token{modules::TokenKind::FrameEnd, work, nullptr, 0});
    const std::shared_ptr<modules::FrameWork> done = pipeline_.done.read();
    ++frames_done_;
    if (sink_) sink_(i, *done);
  }
  finished_ = true;
  finished_event_.notify(sc_core::SC_ZERO_TIME);
}

}  // namespace hsvsim::testbench
