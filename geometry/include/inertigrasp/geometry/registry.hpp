// Moved to the core target (core/include/inertigrasp/core/registry.hpp), which
// every module links without geometry's heavy dependencies; this header
// keeps existing includes working. The names stay where they were.
#pragma once

#include <inertigrasp/core/registry.hpp>
