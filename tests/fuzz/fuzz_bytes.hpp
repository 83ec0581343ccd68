// Decoding libFuzzer's byte strings into numbers (docs/reliability.md, "Fuzzing").
//
// libFuzzer mutates bytes; the targets need doubles that are mostly
// "reasonable" (so that the code under test gets past its input checks and
// into the geometry) but also every hostile value: NaN, +-inf, -0, the
// extremes of double range, denormals and arbitrary bit patterns. One
// selector byte chooses the class of each number, so a mutation of a single
// byte moves a value between classes. Reading past the end gives zeros (and
// `exhausted()`), so every byte string decodes to something.
//
// The encoding (tests/fuzz/make_seeds.py writes seeds in it):
//   selector s <  128: the grid value (s - 64) / 16, in [-4, 4), step 1/16;
//   128 <= s < 192:   next byte b: (b / 256 + 1) x 10^(s - 160)
//                     (1e-32 .. 2e31, either sign by b's low bit);
//   192 <= s < 200:   a special: 0, -0, NaN, +inf, -inf, DBL_MAX, DBL_MIN,
//                     the smallest denormal;
//   s >= 200:         the next 8 bytes, little-endian, as a raw double.
// `nice()` stays true while every value read so far came from the grid: the
// targets assert cross-method agreement only on such well-scaled inputs.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace inertigrasp::fuzz {

class FuzzBytes {
 public:
  FuzzBytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() {
    if (position_ >= size_) {
      exhausted_ = true;
      return 0;
    }
    return data_[position_++];
  }

  /// A byte-selected double (see the encoding above).
  double number() {
    const std::uint8_t s = byte();
    if (s < 128) return (static_cast<int>(s) - 64) / 16.0;
    nice_ = false;
    if (s < 192) {
      const std::uint8_t b = byte();
      const double magnitude = (b / 256.0 + 1.0) * std::pow(10.0, static_cast<int>(s) - 160);
      return (b & 1) ? -magnitude : magnitude;
    }
    switch (s) {
      case 192: return 0.0;
      case 193: return -0.0;
      case 194: return std::numeric_limits<double>::quiet_NaN();
      case 195: return std::numeric_limits<double>::infinity();
      case 196: return -std::numeric_limits<double>::infinity();
      case 197: return std::numeric_limits<double>::max();
      case 198: return std::numeric_limits<double>::min();
      case 199: return std::numeric_limits<double>::denorm_min();
      default: break;
    }
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= std::uint64_t{byte()} << (8 * k);
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  /// What is left, for targets that hand the rest to a parser.
  const std::uint8_t* rest() const { return data_ + position_; }
  std::size_t rest_size() const { return size_ - position_; }

  bool nice() const { return nice_; }
  bool exhausted() const { return exhausted_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
  bool nice_ = true;
  bool exhausted_ = false;
};

}  // namespace inertigrasp::fuzz
