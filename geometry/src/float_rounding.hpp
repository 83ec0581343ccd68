// double -> float conversions rounded outwards, so that a float box or
// radius built from double data never shrinks it. round_down/round_up give
// the nearest float on the right side by comparing it with the double;
// float_below/float_above step once past the nearest float, a priori, for
// loops that GCC 12 vectorises: it can fold the comparison's round trip
// away there (docs/maintaining.md), and one step out is always outside.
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

/// A float < x (<= x when x is -inf), whatever the compiler does with the
/// round trip: the nearest float, one step down.
inline float float_below(double x) {
  return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity());
}

/// A float > x (>= x when x is +inf): the nearest float, one step up.
inline float float_above(double x) {
  return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity());
}

}  // namespace inertigrasp::geometry::detail
