// Private to geometry: exact position keys for welding bitwise-equal
// vertices (repair_soup.cpp, import.cpp). -0 and +0 are the same key.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <cstring>

namespace inertigrasp::geometry::detail {

struct PositionKey {
  double x, y, z;
  explicit PositionKey(const Eigen::Vector3d& p) : x(p.x() + 0.0), y(p.y() + 0.0), z(p.z() + 0.0) {}  // + 0.0: -0 -> +0
  bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    auto bits = [](double d) {
      std::uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      return b;
    };
    std::uint64_t h = bits(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= bits(k.y) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    h ^= bits(k.z) + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

}  // namespace inertigrasp::geometry::detail
