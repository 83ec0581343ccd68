// fork + pipe around run_object_job() (batch_isolation.hpp).
#include "batch_isolation.hpp"

#include <nlohmann/json.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <string>

namespace inertigrasp::apps {
namespace {

nlohmann::json encode(const ObjectOutcome& o) {
  nlohmann::json j = {{"status", static_cast<int>(o.status)}, {"seconds", o.seconds}, {"error", o.error}};
  if (o.facets) j["facets"] = *o.facets;
  if (o.grasps) j["grasps"] = *o.grasps;
  if (o.best_quality) j["best_quality"] = *o.best_quality;
  return j;
}

void decode(const nlohmann::json& j, ObjectOutcome& o) {
  o.status = static_cast<ObjectOutcome::Status>(j.at("status").get<int>());
  o.seconds = j.at("seconds").get<double>();
  o.error = j.at("error").get<std::string>();
  if (j.contains("facets")) o.facets = j["facets"].get<std::uint64_t>();
  if (j.contains("grasps")) o.grasps = j["grasps"].get<std::uint64_t>();
  // JSON has no NaN: nlohmann writes null for it.
  if (j.contains("best_quality") && j["best_quality"].is_number()) o.best_quality = j["best_quality"].get<double>();
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

ObjectOutcome failed(const ManifestEntry& entry, const std::filesystem::path& out_dir, std::string error,
                     double seconds) {
  ObjectOutcome o;
  o.index = entry.index;
  o.name = entry.name;
  o.status = ObjectOutcome::Status::Failed;
  o.error = std::move(error);
  o.seconds = seconds;
  const std::filesystem::path file = error_file_path(out_dir, entry);
  const std::filesystem::path partial = file.string() + ".partial";
  std::ofstream(partial, std::ios::trunc) << entry.file << ": " << o.error << "\n";
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  return o;
}

}  // namespace

ObjectOutcome run_object_job_isolated(const ManifestEntry& entry, const BatchPlanSettings& settings,
                                      const std::filesystem::path& out_dir) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  int fds[2];
  if (::pipe(fds) != 0) return failed(entry, out_dir, std::string("cannot create a pipe: ") + std::strerror(errno), 0);
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return failed(entry, out_dir, std::string("cannot fork: ") + std::strerror(errno), 0);
  }
  if (child == 0) {
    // Only the own pipe stays open: a sibling child holding another job's
    // write end would delay that job's end-of-answer until it exits.
    ::close_range(3, static_cast<unsigned>(fds[1]) - 1, 0);
    ::close_range(static_cast<unsigned>(fds[1]) + 1, ~0U, 0);
    // Killing the batch (Ctrl-C reaches the whole process group anyway; a
    // SIGKILL of the parent alone does not) also ends its planners.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(3);
    int code = 0;
    try {
      write_all(fds[1], encode(run_object_job(entry, settings, out_dir)).dump());
    } catch (...) {
      code = 3;  // no answer: the parent reports it
    }
    ::close(fds[1]);
    ::_exit(code);  // no static destructors or atexit handlers of the parent's copy
  }
  ::close(fds[1]);
  const std::string answer = read_all(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return failed(entry, out_dir,
                  "the planning process crashed (signal " + std::to_string(signal) + ", " + strsignal(signal) +
                      "), e.g. a mesh reader aborting on a malformed file",
                  elapsed());
  }
  ObjectOutcome outcome;
  outcome.index = entry.index;
  outcome.name = entry.name;
  try {
    decode(nlohmann::json::parse(answer), outcome);
  } catch (const std::exception&) {
    return failed(entry, out_dir,
                  "the planning process exited with status " + std::to_string(WEXITSTATUS(status)) +
                      " without a result",
                  elapsed());
  }
  return outcome;
}

}  // namespace inertigrasp::apps
