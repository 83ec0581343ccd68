// Option validators shared by the subcommands. CLI11's PositiveNumber and
// NonNegativeNumber let NaN through (every comparison with NaN is false) and
// print the range as "0.000000 to 1797693...": these reject NaN and inf, and
// say in a few words what is accepted. CLI11 runs a validator on the option's
// text before converting it, so a value that is not a number at all gets the
// same message instead of "Could not convert". main() prints the message as
// "inertigrasp: --option: ..." and exits 2.
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

namespace inertigrasp::apps {

namespace detail {

/// The whole text as a double, or NaN with `ok` false when it is not one.
inline double parse_real(const std::string& text, bool& ok) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(begin, &end);
  ok = !text.empty() && end == begin + text.size() && errno != ERANGE;
  return x;
}

}  // namespace detail

enum class RealBound { Any, NonNegative, Positive };

/// A finite real number, optionally >= 0 or > 0.
inline CLI::Validator finite_real(RealBound bound = RealBound::Any) {
  const std::string accepted = bound == RealBound::Positive      ? "a finite number > 0"
                               : bound == RealBound::NonNegative ? "a finite number >= 0"
                                                                 : "a finite number";
  return CLI::Validator(
      [bound, accepted](std::string& text) -> std::string {
        bool ok = false;
        const double x = detail::parse_real(text, ok);
        const bool in_range = ok && std::isfinite(x) && (bound != RealBound::NonNegative || x >= 0.0) &&
                              (bound != RealBound::Positive || x > 0.0);
        return in_range ? std::string() : "'" + text + "' (accepted: " + accepted + ")";
      },
      accepted);
}

/// A whole number in [lo, hi] (written in decimal, no sign for lo >= 0).
inline CLI::Validator integer_between(std::uint64_t lo, std::uint64_t hi) {
  const std::string accepted = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, accepted](std::string& text) -> std::string {
        bool digits = !text.empty() && text.size() <= 20;
        for (const char c : text) digits = digits && c >= '0' && c <= '9';
        if (digits) {
          errno = 0;
          const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
          if (errno != ERANGE && v >= lo && v <= hi) return {};
        }
        return "'" + text + "' (accepted: " + accepted + ")";
      },
      accepted);
}

}  // namespace inertigrasp::apps
