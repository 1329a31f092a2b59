#pragma once
// Files written atomically: the content goes to "<path>.partial" and is renamed into
// place only when complete, so an interrupted or failed run leaves no half-written output.

#include <string>
#include <string_view>

namespace hsvsim::testbench {

// Writes bytes to path atomically; throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Creates a directory and its parents; throws std::runtime_error naming it on failure.
void makeDirectories(const std::string& path);

}  // namespace hsvsim::testbench
