#pragma once
// The fuzz input as a file: the loaders under test read paths, not buffers. One scratch
// file per process, rewritten for every input, named with the extension the loader
// dispatches on.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace hsvsim::fuzz {

inline std::string writeFuzzInput(const std::uint8_t* data, std::size_t size,
                                  const std::string& extension) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hsvsim_fuzz_" + std::to_string(::getpid()) + extension))
                               .string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace hsvsim::fuzz
