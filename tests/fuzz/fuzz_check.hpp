// FUZZ_CHECK(condition, message): an invariant of the code under test. When
// it fails, the message goes to stderr and the process aborts, which
// libFuzzer records as a crash (and the replay test as a failure). Unlike
// assert() it is not compiled out in Release builds.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>

#define FUZZ_CHECK(condition, message)                                                        \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      std::ostringstream fuzz_check_out_;                                                     \
      fuzz_check_out_ << message;                                                             \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n  %s\n", __FILE__, __LINE__, #condition, \
                   fuzz_check_out_.str().c_str());                                            \
      std::abort();                                                                           \
    }                                                                                         \
  } while (false)
