// What a benchmark result was measured on and built from (OMPL records the
// same beside every run): host name, CPU model, hardware threads, compiler,
// build type, git commit of the source tree, library version.
#pragma once

#include <string>

namespace inertigrasp::bench {

struct SystemInfo {
  std::string host;
  std::string cpu;  ///< /proc/cpuinfo "model name", or "unknown"
  int cores = 0;    ///< std::thread::hardware_concurrency()
  std::string compiler, build_type;
  /// `git rev-parse HEAD` of the source tree at run time, with "+dirty" when
  /// tracked files differ from it; the configure-time commit when git is
  /// not available.
  std::string git_commit;
  std::string library_version;
};

/// Gathers the above once (runs git; about 10 ms).
[[nodiscard]] SystemInfo system_info();

}  // namespace inertigrasp::bench
