#pragma once
// Image outputs of docs/cli.md. Buffers are row-major with row 0 at the bottom (window y
// up); every file is written top row first, as displayed.

#include <cstdint>
#include <string>
#include <vector>

namespace hsvsim::report {

// 8-bit grey, binary PGM (P5).
void writePgm(const std::string& path, std::uint32_t width, std::uint32_t height,
              const std::vector<std::uint8_t>& pixels);

// float32 grey, PFM ("Pf"); PFM stores the bottom row first, which is our row 0.
void writePfm(const std::string& path, std::uint32_t width, std::uint32_t height,
              const std::vector<float>& pixels);

// 8-bit RGB PNG.
void writePng(const std::string& path, std::uint32_t width, std::uint32_t height,
              const std::vector<std::uint8_t>& rgb);

}  // namespace hsvsim::report
