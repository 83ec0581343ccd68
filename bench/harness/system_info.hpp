// What a benchmark result was measured on and built from (OMPL records the
// same beside every run): host name, CPU model, hardware threads, compiler,
// build type, git commit of the source tree, library version.
#pragma once

#include <optional>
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

/// The 1-minute load average (/proc/loadavg), or nullopt where it cannot be read.
[[nodiscard]] std::optional<double> load_average();

/// CPU time consumed so far by every thread of this process, in seconds.
[[nodiscard]] double process_cpu_seconds();

}  // namespace inertigrasp::bench
