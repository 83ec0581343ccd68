// Error types shared by every inertigrasp module.
//
// The library follows three error tiers (docs/design.md, after Drake): bad user input
// throws `InputError` with a message naming the file or value and what would
// be accepted; a case an algorithm cannot decide is a status in its result
// struct, never an exception; an internal invariant is an assertion.
#pragma once

#include <stdexcept>
#include <string>

namespace inertigrasp {

/// Thrown when user input (a file, an option, a value) cannot be used. The
/// message is one line, names the offending input and says what is accepted.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace inertigrasp
