// What the Embree-backed queries (the ray scene and the feature-edge index)
// share: one process-wide device, and double -> float conversions rounded
// outwards, so that a float box or radius never shrinks a double one.
#pragma once

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

namespace inertigrasp::geometry::detail {

/// The process's Embree device, created on first use and never released:
/// a device owns Embree's thread pool, far too costly per scene.
RTCDevice shared_embree_device();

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
