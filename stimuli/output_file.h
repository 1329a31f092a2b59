#pragma once
// An output file being written. Where the path names a regular file, or nothing yet, the
// bytes go to "<path>.partial" and commit() renames that over the path, so a failed run
// never leaves a half-written file behind. Anything else the path names (a device such as
// /dev/null, a FIFO, a symbolic link) is written through directly and never replaced: as
// root, a rename would put a regular file in place of the device node. A directory is an
// error. writeFileAtomically and makeDirectories are the two uses every output room makes of it.

#include <cstdio>
#include <string>
#include <string_view>

namespace hsvsim::stimuli {

// Whether `path` names something other than a regular file, so that an output there must
// be written through rather than renamed into place (false when nothing is there).
bool isSpecialOutputPath(const std::string& path);

class OutputFile {
 public:
  // Opens the output; throws std::runtime_error naming the path on failure.
  explicit OutputFile(std::string path);
  ~OutputFile();  // discards a partial file unless commit() was called
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Throws std::runtime_error naming the path when the bytes cannot be written.
  void write(const void* data, std::size_t bytes);
  // Flushes, closes and moves the output into place; throws std::runtime_error on failure.
  void commit();

 private:
  std::string path_, partial_;  // partial_ empty when writing through
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes bytes to path through an OutputFile; throws std::runtime_error naming the path on
// failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Creates a directory and its parents; throws std::runtime_error naming it on failure.
void makeDirectories(const std::string& path);

}  // namespace hsvsim::stimuli
