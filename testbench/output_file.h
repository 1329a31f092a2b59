#pragma once
// Output files of a run, written through stimuli::OutputFile: "<path>.partial" renamed into
// place when complete, so an interrupted or failed run leaves no half-written output; a
// device or FIFO given as the path is written, never replaced.

#include <string>
#include <string_view>

namespace hsvsim::testbench {

// Writes bytes to path atomically; throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Creates a directory and its parents; throws std::runtime_error naming it on failure.
void makeDirectories(const std::string& path);

}  // namespace hsvsim::testbench
