// Morton (Z-order) sorting of points: nearby points get nearby positions,
// which is what the BVH builds and the self-overlap traversal rely on for
// locality. Shared by the ray scene's triangle order (embree_support.cpp)
// and the self-intersection broad phase (box_overlap_pairs.hpp).
#pragma once

#include <inertigrasp/core/triangle_mesh.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace inertigrasp::geometry::detail {

/// 21 bits of x in every third bit (Morton interleave).
inline std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

/// 0 .. n-1 sorted by the Morton code of point(i) on a 2^21 grid over
/// `box` (points outside are clamped to it; ties by index, so the order is
/// deterministic).
template <class PointOf>
std::vector<std::uint32_t> morton_sort(std::size_t n, const Box3& box, PointOf&& point) {
  const Eigen::Vector3d extent = (box.max - box.min).cwiseMax(std::numeric_limits<double>::min());
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = point(i);
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double unit = std::clamp((p[k] - box.min[k]) / extent[k], 0.0, 1.0);
      code |= spread_bits(static_cast<std::uint64_t>(unit * 2097151.0)) << k;
    }
    keyed[i] = {code, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace inertigrasp::geometry::detail
