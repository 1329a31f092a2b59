#pragma once
// Reads frame streams, text (.hsvs) or binary (.hsvb), one frame at a time so that memory
// stays bounded by the largest frame. The format is chosen by the file's first bytes.
// Every malformed input is a StreamError naming the file and line (or record offset).

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "golden/frame.h"

namespace hsvsim::stimuli {

class StreamReader {
 public:
  // Longest text line accepted; a longer one is an error, never an allocation.
  static constexpr std::size_t kMaxLineBytes = 64 * 1024;

  explicit StreamReader(const std::string& path);
  ~StreamReader();
  StreamReader(const StreamReader&) = delete;
  StreamReader& operator=(const StreamReader&) = delete;

  // Reads the next frame into `frame`; false at the clean end of the stream.
  bool next(golden::Frame& frame);

  bool isBinary() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads every frame of a stream.
std::vector<golden::Frame> readStream(const std::string& path);

}  // namespace hsvsim::stimuli
