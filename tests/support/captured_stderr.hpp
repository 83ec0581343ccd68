// Everything written to file descriptor 2 (stderr, including output from C
// libraries such as qhull that bypass std::cerr) while a callable runs.
// Tests use it to assert that degenerate input is reported as a status, not
// printed.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

namespace inertigrasp::test {

inline std::string captured_stderr(const std::function<void()>& body) {
  std::fflush(stderr);
  FILE* capture = std::tmpfile();
  if (!capture) throw std::runtime_error("captured_stderr: no temporary file");
  const int saved = ::dup(2);
  ::dup2(::fileno(capture), 2);
  body();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::string text;
  std::rewind(capture);
  for (int c; (c = std::fgetc(capture)) != EOF;) text.push_back(static_cast<char>(c));
  std::fclose(capture);
  return text;
}

}  // namespace inertigrasp::test
