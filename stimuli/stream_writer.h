#pragma once
// Writes frame streams, text (.hsvs, shortest round-trip decimal floats) or binary
// (.hsvb). Output goes to a temporary file renamed into place by commit(), so a failed
// run never leaves a half-written stream behind.

#include <cstdio>
#include <memory>
#include <string>

#include "golden/frame.h"

namespace hsvsim::stimuli {

enum class StreamEncoding { Text, Binary };

// .hsvb is binary; anything else is text.
StreamEncoding encodingForPath(const std::string& path);

class StreamWriter {
 public:
  StreamWriter(const std::string& path, StreamEncoding encoding);
  ~StreamWriter();  // discards the output unless commit() was called
  StreamWriter(const StreamWriter&) = delete;
  StreamWriter& operator=(const StreamWriter&) = delete;

  void write(const golden::Frame& frame);
  // Flushes and moves the output into place; throws std::runtime_error on failure.
  void commit();

 private:
  void put(const void* data, std::size_t n);
  void writeText(const golden::Frame& frame);
  void writeBinary(const golden::Frame& frame);

  std::string path_, temp_path_;
  StreamEncoding encoding_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes all frames to path in the encoding its extension names.
void writeStream(const std::string& path, const std::vector<golden::Frame>& frames);

}  // namespace hsvsim::stimuli
