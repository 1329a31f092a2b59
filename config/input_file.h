#pragma once
// Input files read whole, within limits: only a regular file is read (a directory, device,
// FIFO or socket is refused by name, so `/dev/zero` cannot feed an unbounded read), and a
// file above its limit is refused before any of it is allocated. docs/limits.md lists the
// limits and their reasons.

#include <cstdint>
#include <string>

namespace hsvsim::config {

// Scene descriptions and configuration files.
inline constexpr std::uint64_t kMaxJsonFileBytes = 64ull << 20;

// The bytes of `path`; throws InputError naming the file and what is wrong with it.
std::string readInputFile(const std::string& path, std::uint64_t max_bytes);

// Throws InputError unless `path` names a regular file that can be opened for reading;
// for readers that stream a file rather than load it whole.
void requireRegularFile(const std::string& path);

}  // namespace hsvsim::config
