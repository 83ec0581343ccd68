// double -> float conversions rounded outwards, so that a float box or
// radius built from double data never shrinks it.
#pragma once

#include <cmath>
#include <limits>

namespace inertigrasp::geometry::detail {

/// The largest float <= x.
inline float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

/// The smallest float >= x.
inline float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace inertigrasp::geometry::detail
