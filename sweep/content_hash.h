#pragma once
// SHA-256 (FIPS 180-4), for naming sweep points by the content of what determines their
// result: the same inputs give the same name on every machine and in every run.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace hsvsim::sweep {

class ContentHash {
 public:
  ContentHash();
  void add(std::string_view bytes);
  // The digest as 64 lowercase hex digits; the hash takes no more input after it.
  std::string hex();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> block_{};
  std::size_t block_used_ = 0;
  std::uint64_t length_ = 0;  // bytes added
};

// The digest of one string.
std::string contentHash(std::string_view bytes);

// The digest of a file's bytes; throws std::runtime_error naming the file when it cannot be
// read.
std::string fileHash(const std::string& path);

}  // namespace hsvsim::sweep
