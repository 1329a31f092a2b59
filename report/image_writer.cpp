#include "report/image_writer.h"

#include <cstring>
#include <stdexcept>

#include <stb_image_write.h>

#include "stimuli/output_file.h"

namespace hsvsim::report {
namespace {

void checkSize(const std::string& path, std::size_t have, std::size_t want) {
  if (have != want) throw std::runtime_error(path + ": image buffer has the wrong size");
}

}  // namespace

void writePgm(const std::string& path, std::uint32_t width, std::uint32_t height,
              const std::vector<std::uint8_t>& pixels) {
  checkSize(path, pixels.size(), std::size_t{width} * height);
  std::string out = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + pixels.size());
  for (std::uint32_t row = 0; row < height; ++row) {
    std::memcpy(&out[header + std::size_t{row} * width],
                &pixels[std::size_t{height - 1 - row} * width], width);
  }
  stimuli::writeFileAtomically(path, out);
}

void writePfm(const std::string& path, std::uint32_t width, std::uint32_t height,
              const std::vector<float>& pixels) {
  checkSize(path, pixels.size(), std::size_t{width} * height);
  // A negative scale marks little-endian data.
  std::string out = "Pf\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
  const std::size_t header = out.size();
  out.resize(header + pixels.size() * 4);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, &pixels[i], 4);
    for (int b = 0; b < 4; ++b) out[header + 4 * i + b] = static_cast<char>(bits >> (8 * b));
  }
  stimuli::writeFileAtomically(path, out);
}

void writePng(const std::string& path, std::uint32_t width, std::uint32_t height,
              const std::vector<std::uint8_t>& rgb) {
  checkSize(path, rgb.size(), std::size_t{width} * height * 3);
  std::string out;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  // stb writes top row first from a pointer and a stride; start at our top row.
  const int stride = static_cast<int>(width * 3);
  const std::uint8_t* top = rgb.data() + std::size_t{height - 1} * width * 3;
  if (!stbi_write_png_to_func(sink, &out, static_cast<int>(width), static_cast<int>(height), 3, top,
                              -stride)) {
    throw std::runtime_error(path + ": PNG encoding failed");
  }
  stimuli::writeFileAtomically(path, out);
}

}  // namespace hsvsim::report
