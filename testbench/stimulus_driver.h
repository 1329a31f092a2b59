#pragma once
// Feeds a pipeline frame by frame (FrameBegin, one Volume token per shadow volume,
// FrameEnd), waits for each frame to come back, and hands it to a sink.

#include <functional>
#include <memory>
#include <vector>

#include <systemc>

#include "golden/frame.h"
#include "modules/pipeline.h"

namespace hsvsim::testbench {

class StimulusDriver : public sc_core::sc_module {
 public:
  using FrameSink = std::function<void(std::size_t frame, const modules::FrameWork&)>;

  StimulusDriver(const sc_core::sc_module_name& name, modules::Pipeline& pipeline,
                 const std::vector<golden::Frame>& frames, FrameSink sink);

  bool finished() const { return finished_; }
  const sc_core::sc_event& finishedEvent() const { return finished_event_; }
  std::size_t framesDone() const { return frames_done_; }

 private:
  void run();

  modules::Pipeline& pipeline_;
  const std::vector<golden::Frame>& frames_;
  FrameSink sink_;
  bool finished_ = false;
  std::size_t frames_done_ = 0;
  sc_core::sc_event finished_event_;
};

}  // namespace hsvsim::testbench
