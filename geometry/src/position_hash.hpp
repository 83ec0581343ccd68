// Private to geometry: exact position keys for welding bitwise-equal
// vertices (repair_soup.cpp, import.cpp). -0 and +0 are the same key.
#pragma once

#include <Eigen/Core>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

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

/// The first index recorded at each position (bitwise-equal coordinates,
/// -0 == +0), by linear probing over the indices themselves, at most half
/// full: a 4-byte slot per position where std::unordered_map allocated a
/// node. The positions live with the caller, which passes position(i) to
/// read the one recorded for index i.
class FirstAtPosition {
 public:
  /// Room for at most `capacity` distinct positions.
  explicit FirstAtPosition(std::size_t capacity)
      : slots_(std::bit_ceil(2 * capacity + 2), kEmpty), mask_(slots_.size() - 1) {}

  /// The index recorded at p's position if there is one; else records
  /// `index` for it and returns `index`.
  template <class PositionOf>
  std::uint32_t find_or_insert(const Eigen::Vector3d& p, std::uint32_t index, PositionOf&& position) {
    const PositionKey key(p);
    for (std::size_t h = PositionHash{}(key) & mask_;; h = (h + 1) & mask_) {
      const std::uint32_t slot = slots_[h];
      if (slot == kEmpty) {
        slots_[h] = index;
        return index;
      }
      if (PositionKey(position(slot)) == key) return slot;
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> slots_;
  std::size_t mask_;
};

}  // namespace inertigrasp::geometry::detail
