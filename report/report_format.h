#pragma once
// Number formatting shared by the text reports.

#include <cstdio>
#include <string>

namespace hsvsim::report {

// "2.50:1", or "-" when value is not positive.
inline std::string ratio(double reference, double value) {
  if (value <= 0.0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f:1", reference / value);
  return buf;
}

inline std::string formatValue(double v) {
  char buf[32];
  if (v >= 100.0) {
    std::snprintf(buf, sizeof buf, "%.1f", v);
  } else if (v >= 1.0) {
    std::snprintf(buf, sizeof buf, "%.2f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4f", v);
  }
  return buf;
}

}  // namespace hsvsim::report
