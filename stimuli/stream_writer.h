#pragma once
// Writes frame streams, text (.hsvs, shortest round-trip decimal floats) or binary
// (.hsvb), through an OutputFile: a failed run never leaves a half-written stream behind,
// and a device or FIFO named as the output is written, never replaced. A value the reader
// would refuse (NaN, infinity, a magnitude above kMaxStreamCoordinate) is refused here
// with the frame and record named, before it is written.

#include <string>
#include <vector>

#include "golden/frame.h"
#include "stimuli/output_file.h"

namespace hsvsim::stimuli {

enum class StreamEncoding { Text, Binary };

// .hsvb is binary; anything else is text.
StreamEncoding encodingForPath(const std::string& path);

class StreamWriter {
 public:
  StreamWriter(const std::string& path, StreamEncoding encoding);
  // Discards the output unless commit() was called.

  // Throws StreamError naming the frame and record when a value cannot be stored.
  void write(const golden::Frame& frame);
  // Flushes and moves the output into place; throws std::runtime_error on failure.
  void commit() { out_.commit(); }

 private:
  void put(const void* data, std::size_t n);
  void writeText(const golden::Frame& frame);
  void writeBinary(const golden::Frame& frame);

  std::string path_;
  StreamEncoding encoding_;
  OutputFile out_;
};

// Writes all frames to path in the encoding its extension names.
void writeStream(const std::string& path, const std::vector<golden::Frame>& frames);

// What a frame holds, as `hsvsim stimuli` prints it: "12 occluder triangles, 30 shadow-volume
// triangles in 3 volumes (1 Z-fail, 2 Z-pass)".
std::string describeFrame(const golden::Frame& frame);

}  // namespace hsvsim::stimuli
