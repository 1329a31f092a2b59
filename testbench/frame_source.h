#pragma once
// The frames a command runs: a range of a scene's walkthrough, or every frame of a stream
// file. Opening checks the input (before any output is made); frames then come one at a
// time.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "golden/frame.h"
#include "stimuli/stream_reader.h"
#include "stimuli/walkthrough.h"

namespace hsvsim::testbench {

// An inclusive range of frame indices, "A..B" on the command line.
struct FrameRange {
  std::uint32_t first = 0, last = 0;
};

// "A..B" or "A" with A <= B; nullopt otherwise.
std::optional<FrameRange> readFrameRange(const std::string& text);
// "WxH" with each in 1..16384; nullopt otherwise.
std::optional<std::pair<std::uint32_t, std::uint32_t>> readResolution(const std::string& text);

// Parses "A..B" or "A"; false with a message on stderr otherwise.
bool parseFrameRange(const std::string& text, FrameRange& out);

// The scene a command runs when given neither a stream nor a scene.
inline constexpr const char* kDefaultScene = "knights";

struct InputOptions {
  std::string stream;  // a stream file, instead of a scene
  std::string scene;   // a scene file or built-in scene name; empty: kDefaultScene
  bool has_frames = false;
  FrameRange frames;
  std::uint32_t width = 0, height = 0;  // a scene's resolution instead of its own; 0: keep
  // A scene's submission order instead of its own (docs/scene-format.md).
  std::optional<stimuli::VolumeOrder> volume_order;
  std::optional<stimuli::TriangleOrder> triangle_order;
};

// Parses "WxH" (each 1..16384) into options; false with a message on stderr otherwise.
bool parseResolution(const std::string& text, InputOptions& options);

class FrameSource {
 public:
  // Throws config::InputError for a bad scene or stream, or a frame range outside the
  // walkthrough, with the message to print.
  explicit FrameSource(const InputOptions& options);

  // The next frame; false at the end. Throws config::InputError on malformed input.
  bool next(golden::Frame& frame);
  // How many frames a scene's range holds; nullopt for a stream, which may be a pipe.
  std::optional<std::uint32_t> frameCount() const;
  // "scene knights" or the stream's path.
  const std::string& description() const { return description_; }

 private:
  std::string description_;
  std::optional<stimuli::Walkthrough> walk_;
  std::optional<stimuli::StreamReader> reader_;
  std::uint32_t first_index_ = 0, next_index_ = 0, last_index_ = 0;
};

}  // namespace hsvsim::testbench
