// Replays fuzz inputs through a target's LLVMFuzzerTestOneInput without
// libFuzzer, so that the normal test suite (CTest, any compiler, no
// sanitizer needed) runs every seed of tests/fuzz/corpus/<target>/ and every
// crash ever found, tests/fuzz/regressions/<target>/.
//
// Usage: <target>_replay PATH...   (files, or folders whose regular files are
// all replayed in name order; names starting with '.' are skipped; a missing
// folder counts as empty). A failed invariant aborts (fuzz_check.hpp) and an
// escaped exception terminates, which CTest reports as a failure; so does
// finding no input at all.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputs_in(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) return {path};
  if (!std::filesystem::is_directory(path, error)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(path))
    if (entry.is_regular_file() && !entry.path().filename().string().starts_with("."))
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t replayed = 0;
  for (int a = 1; a < argc; ++a) {
    for (const auto& file : inputs_in(argv[a])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::fprintf(stderr, "replay %s (%zu bytes)\n", file.c_str(), bytes.size());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++replayed;
    }
  }
  std::printf("%zu inputs replayed\n", replayed);
  if (replayed == 0) {
    std::fprintf(stderr, "no input found in the given paths\n");
    return 1;
  }
  return 0;
}
