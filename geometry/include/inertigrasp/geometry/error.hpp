// Moved to the core target (core/include/inertigrasp/core/error.hpp), which
// every module links without geometry's heavy dependencies; this header
// keeps existing includes working. The names stay where they were.
#pragma once

#include <inertigrasp/core/error.hpp>
