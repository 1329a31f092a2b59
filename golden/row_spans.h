#pragma once
// Scanline coverage: the pixel centres a triangle covers in each row form one span
// [x0, x1). The spans follow from the integer edge functions by exact rational stepping
// from row to row (no division per row), so they agree with RasterTriangle::covers at
// every pixel.

#include <algorithm>
#include <cstdint>

#include "golden/raster_triangle.h"

namespace hsvsim::golden {

namespace detail {

inline std::int64_t floorDiv(std::int64_t a, std::int64_t d) {  // d > 0
  std::int64_t q = a / d;
  if (a % d != 0 && a < 0) --q;
  return q;
}

// Tracks q = floor(n / d) while n advances by a constant step each row.
struct FloorStepper {
  std::int64_t q = 0, r = 0, d = 1, dq = 0, dr = 0;
  void start(std::int64_t n, std::int64_t divisor, std::int64_t step) {
    d = divisor;
    q = floorDiv(n, d);
    r = n - q * d;
    dq = floorDiv(step, d);
    dr = step - dq * d;
  }
  // Branch-free: the carry follows the slope's fraction, which no predictor learns.
  void advance() {
    r += dr;
    const std::int64_t carry = r >= d ? 1 : 0;
    q += dq + carry;
    r -= carry * d;
  }
};

}  // namespace detail

// Calls fn(py, x0, x1) for every row of rect with a non-empty covered span, clipped to
// rect's columns.
template <typename Fn>
inline void forEachRowSpan(const RasterTriangle& t, const PixelRect& rect, Fn&& fn) {
  if (t.degenerate || rect.empty()) return;
  // Edge i at pixel (px, py): A px + B py + C > 0, with A, B in sub-pixel steps.
  // A > 0 bounds the span on the left:  px >= floor((-B py - C) / A) + 1.
  // A < 0 bounds it on the right:       px <  floor((B py + C - 1) / -A) + 1.
  // A = 0 keeps or empties the row:     B py + C > 0.
  detail::FloorStepper left[3], right[3];
  int n_left = 0, n_right = 0;
  std::int64_t flat_value[3];
  std::int64_t flat_step[3];
  int n_flat = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t a = t.edge_a[i] * kSubpixelOne, b = t.edge_b[i] * kSubpixelOne;
    const std::int64_t c0 = b * rect.y0 + t.edge_c[i];  // B py + C at the first row
    if (a > 0) {
      left[n_left++].start(-c0, a, -b);
    } else if (a < 0) {
      right[n_right++].start(c0 - 1, -a, b);
    } else {
      flat_value[n_flat] = c0;
      flat_step[n_flat++] = b;
    }
  }
  for (std::int32_t py = rect.y0; py < rect.y1; ++py) {
    std::int64_t x0 = rect.x0, x1 = rect.x1;
    for (int i = 0; i < n_left; ++i) x0 = std::max(x0, left[i].q + 1);
    for (int i = 0; i < n_right; ++i) x1 = std::min(x1, right[i].q + 1);
    bool row_open = true;
    for (int i = 0; i < n_flat; ++i) row_open = row_open && flat_value[i] > 0;
    if (row_open && x0 < x1) fn(py, static_cast<std::int32_t>(x0), static_cast<std::int32_t>(x1));
    for (int i = 0; i < n_left; ++i) left[i].advance();
    for (int i = 0; i < n_right; ++i) right[i].advance();
    for (int i = 0; i < n_flat; ++i) flat_value[i] += flat_step[i];
  }
}

}  // namespace hsvsim::golden
