#include "system_info.hpp"

#include <time.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

namespace inertigrasp::bench {
namespace {

/// stdout of a shell command (trailing newline removed), empty on failure.
std::string command_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) out += buffer.data();
  if (pclose(pipe) != 0) return {};
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

}  // namespace

SystemInfo system_info() {
  SystemInfo info;
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) == 0) info.host = host.data();
  info.cpu = cpu_model();
  info.cores = static_cast<int>(std::thread::hardware_concurrency());
#if defined(__clang__)
  info.compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  info.compiler = std::string("gcc ") + __VERSION__;
#else
  info.compiler = "unknown";
#endif
  info.build_type = INERTIGRASP_BENCH_BUILD_TYPE;
  info.library_version = INERTIGRASP_BENCH_VERSION;
  const std::string source = INERTIGRASP_BENCH_SOURCE_DIR;
  const std::string head = command_output("git -C '" + source + "' rev-parse HEAD 2>/dev/null");
  if (head.empty()) {
    info.git_commit = INERTIGRASP_BENCH_CONFIGURE_COMMIT;
  } else {
    const bool clean = !command_output("git -C '" + source + "' diff --quiet HEAD -- 2>/dev/null && echo clean").empty();
    info.git_commit = head + (clean ? "" : "+dirty");
  }
  return info;
}

std::optional<double> load_average() {
  std::ifstream in("/proc/loadavg");
  double one_minute = 0.0;
  if (!(in >> one_minute)) return std::nullopt;
  return one_minute;
}

double process_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace inertigrasp::bench
