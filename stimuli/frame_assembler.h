#pragma once
// Checks the order of records and assembles them into frames. Shared by the text and
// binary readers so that both reject exactly the same malformed streams.

#include <optional>
#include <string>

#include "golden/frame.h"
#include "stimuli/stream_record.h"

namespace hsvsim::stimuli {

class FrameAssembler {
 public:
  // Feeds one record; `where` prefixes error messages ("scene.hsvs:12"). Returns a frame
  // when the record completes one. Throws StreamError.
  std::optional<golden::Frame> add(const StreamRecord& record, const std::string& where);
  // Called at end of input; throws when a frame is still open.
  void finish(const std::string& where) const;

 private:
  enum class State { BetweenFrames, InFrame, InVolume };
  State state_ = State::BetweenFrames;
  golden::Frame frame_;
  bool has_camera_ = false, has_light_ = false;
  std::string frame_where_, volume_where_;
};

}  // namespace hsvsim::stimuli
