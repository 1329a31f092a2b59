#include "report/figure1.h"

#include <algorithm>
#include <cmath>

#include "golden/tile_grid.h"

namespace hsvsim::report {
namespace {

// Grey level of the scene from depth: inverse depth is linear in eye-space 1/z for a
// perspective projection, which gives a fog-like ramp over the frame's depth range.
std::vector<float> sceneShade(const golden::DepthBuffer& depth) {
  float lo = 1.0f, hi = 0.0f;
  for (float d : depth.data()) {
    if (d < 1.0f) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  std::vector<float> shade(depth.data().size(), -1.0f);
  const float range = hi > lo ? hi - lo : 1.0f;
  for (std::size_t i = 0; i < shade.size(); ++i) {
    const float d = depth.data()[i];
    if (d < 1.0f) shade[i] = 0.35f + 0.65f * std::sqrt(1.0f - (d - lo) / range);
  }
  return shade;
}

void put(std::vector<std::uint8_t>& img, std::uint32_t img_width, std::uint32_t x, std::uint32_t y,
         const float rgb[3]) {
  const std::size_t at = (std::size_t{y} * img_width + x) * 3;
  for (int c = 0; c < 3; ++c) {
    img[at + c] = static_cast<std::uint8_t>(std::lround(std::clamp(rgb[c], 0.0f, 1.0f) * 255.0f));
  }
}

void shaded(float out[3], float shade, bool in_shadow) {
  if (shade < 0.0f) {
    out[0] = 0.10f, out[1] = 0.12f, out[2] = 0.20f;  // background
    return;
  }
  const float k = in_shadow ? 0.35f * shade : shade;
  out[0] = k, out[1] = 0.93f * k, out[2] = 0.80f * k;
}

}  // namespace

std::vector<std::uint8_t> composeFigure1(const golden::DepthBuffer& depth,
                                         const golden::FrameResult& h) {
  const std::uint32_t w = h.width, ht = h.height, img_w = 4 * w;
  std::vector<std::uint8_t> img(std::size_t{img_w} * ht * 3, 0);
  const std::vector<float> shade = sceneShade(depth);
  const golden::TileGrid grid(w, ht, h.options.tile_size);
  auto asFloat = [](const std::uint8_t c[3], float out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(c[i]) / 255.0f;
  };
  for (std::uint32_t y = 0; y < ht; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t p = std::size_t{y} * w + x;
      const std::int32_t tile = grid.tileIndex(static_cast<std::int32_t>(x) / grid.tileSize(),
                                               static_cast<std::int32_t>(y) / grid.tileSize());
      const bool geometry = shade[p] >= 0.0f;
      float rgb[3];
      shaded(rgb, shade[p], h.shadow_mask[p] != 0);
      put(img, img_w, x, y, rgb);
      shaded(rgb, shade[p], geometry && h.tiles.lowres_shadow[tile] != 0);
      put(img, img_w, w + x, y, rgb);
      if (h.tiles.boundary[tile]) {
        asFloat(Figure1Colors::kBoundary, rgb);
      } else {
        shaded(rgb, shade[p], h.shadow_mask[p] != 0);
      }
      put(img, img_w, 2 * w + x, y, rgb);
      if (h.tiles.per_pixel[tile]) {
        asFloat(Figure1Colors::kPerPixel, rgb);
      } else if (h.tiles.lowres_shadow[tile]) {
        asFloat(Figure1Colors::kCopied, rgb);
      } else {
        asFloat(Figure1Colors::kUntouched, rgb);
      }
      put(img, img_w, 3 * w + x, y, rgb);
    }
  }
  return img;
}

}  // namespace hsvsim::report
